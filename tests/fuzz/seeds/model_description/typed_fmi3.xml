<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="typed" instantiationToken="{typed-3}"
    description="one variable of each type" generationTool="written by hand">
  <CoSimulation modelIdentifier="typed" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUState="true" canSerializeFMUState="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.0174532925199433"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <EnumerationType name="Mode"><Item name="slow" value="1"/><Item name="fast" value="2"/></EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="angle" valueReference="1" causality="input" declaredType="Angle" start="0"/>
    <Int64 name="count" valueReference="2" causality="parameter" variability="fixed" start="3"/>
    <Boolean name="on" valueReference="3" causality="parameter" variability="tunable" start="true"/>
    <String name="label" valueReference="4" causality="parameter" variability="fixed"><Start value="x"/></String>
    <Enumeration name="mode" valueReference="5" causality="parameter" variability="fixed" declaredType="Mode" start="2"/>
    <Float64 name="y" valueReference="6" causality="output" initial="calculated"/>
    <Float64 name="x" valueReference="7" causality="local" derivative="8"/>
    <Float64 name="v" valueReference="8" causality="local"/>
    <Float64 name="arr" valueReference="9" causality="output"><Dimension start="3"/></Float64>
    <Float64 name="c" valueReference="10" causality="calculatedParameter" variability="tunable"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies="1 5" dependenciesKind="dependent constant"/>
    <Output valueReference="9" dependencies=""/>
    <ContinuousStateDerivative valueReference="8"/>
    <InitialUnknown valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>
