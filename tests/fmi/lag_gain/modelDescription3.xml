<?xml version="1.0" encoding="UTF-8"?>
<!-- The hand-written test FMU, FMI 3.0 (lag_gain_model.h). g has no `dependencies`: by the standard's
     default it depends on every input. steps is an Int32, which the host ignores. -->
<fmiModelDescription fmiVersion="3.0" modelName="lag_gain" instantiationToken="{a5e0c1d2-lag-gain-fmi3}"
    description="first-order lag y' = (u - y)/T and feedthrough gain g = k v" generationTool="written by hand"
    variableNamingConvention="flat">
  <CoSimulation modelIdentifier="lag_gain" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="T" valueReference="1" causality="parameter" variability="fixed" start="0.1" unit="s"
             description="time constant"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="tunable" start="2"/>
    <Float64 name="u" valueReference="3" causality="input" start="0" description="input of the lag"/>
    <Float64 name="v" valueReference="4" causality="input" start="0" description="input of the gain"/>
    <Float64 name="y" valueReference="5" causality="output" initial="calculated" description="lag output"/>
    <Float64 name="y0" valueReference="6" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="g" valueReference="7" causality="output" initial="calculated" description="k v"/>
    <Int32 name="steps" valueReference="8" causality="output" variability="discrete" initial="exact" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="7"/>
    <Output valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="7"/>
  </ModelStructure>
</fmiModelDescription>
