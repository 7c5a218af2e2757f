, y
