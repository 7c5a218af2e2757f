<?xml version="1.0" encoding="UTF-8"?>
<!-- The hand-written test FMU, FMI 2.0 (lag_gain_model.h). g has no `dependencies`: by the standard's
     default it depends on every input. steps is an Integer, which the host imports as an Int64. -->
<fmiModelDescription fmiVersion="2.0" modelName="lag_gain" guid="{a5e0c1d2-lag-gain-fmi2}"
    description="first-order lag y' = (u - y)/T and feedthrough gain g = k v" generationTool="written by hand"
    variableNamingConvention="flat">
  <CoSimulation modelIdentifier="lag_gain" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="T" valueReference="1" causality="parameter" variability="fixed" description="time constant"><Real start="0.1" unit="s"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="tunable"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="3" causality="input" description="input of the lag"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="4" causality="input" description="input of the gain"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="5" causality="output" initial="calculated" description="lag output"><Real/></ScalarVariable>
    <ScalarVariable name="y0" valueReference="6" causality="parameter" variability="fixed"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="7" causality="output" initial="calculated" description="k v"><Real/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="8" causality="output" variability="discrete" initial="exact"><Integer start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="8"/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
