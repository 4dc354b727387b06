<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PositionDirection" guid="{8cfc2dc0-6edb-fb8d-c9cd-28db7655e476}" description="Distance and heading error from the robot to its target" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PositionDirection" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="cm"><BaseUnit m="1" factor="0.01"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="cm/s"><BaseUnit m="1" s="-1" factor="0.01"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: collisions, arrival, mode switches"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every lifecycle call and every fmi2DoStep"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="120.0" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x" valueReference="0" description="Robot x" causality="input" variability="continuous">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y" valueReference="1" description="Robot y" causality="input" variability="continuous">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="theta" valueReference="2" description="Robot heading, from +y, clockwise positive" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="target_x" valueReference="3" description="Target x" causality="input" variability="continuous">
      <Real start="300.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="target_y" valueReference="4" description="Target y" causality="input" variability="continuous">
      <Real start="200.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="delta_d" valueReference="5" description="Distance to the target" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="delta_theta" valueReference="6" description="theta - atan2(target_x - x, target_y - y), wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="arrived" valueReference="7" description="Within 5 cm of the target at this or an earlier communication point (latched, as in wmr simulate)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="1 2 4 5" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 4 5" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
