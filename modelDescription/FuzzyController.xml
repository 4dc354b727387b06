<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FuzzyController" guid="{6bfd4ec1-4933-e8c2-ec37-744ed758a653}" description="Fuzzy controller `navigation` from navigation.fcl, evaluated exactly by fuzzy-dsl" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FuzzyController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="left" valueReference="0" description="FCL input left, RANGE 0 .. 30" causality="input" variability="continuous">
      <Real start="0.0" min="0.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="front" valueReference="1" description="FCL input front, RANGE 0 .. 30" causality="input" variability="continuous">
      <Real start="0.0" min="0.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="right" valueReference="2" description="FCL input right, RANGE 0 .. 30" causality="input" variability="continuous">
      <Real start="0.0" min="0.0" max="30.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="delta_d" valueReference="3" description="FCL input delta_d, RANGE 0 .. 2000" causality="input" variability="continuous">
      <Real start="0.0" min="0.0" max="2000.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="delta_theta" valueReference="4" description="FCL input delta_theta, RANGE -3.1416 .. 3.1416" causality="input" variability="continuous">
      <Real start="0.0" min="-3.1416" max="3.1416"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="v_left" valueReference="5" description="FCL output v_left, RANGE -5 .. 20" causality="output" variability="continuous" initial="calculated">
      <Real min="-5.0" max="20.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="v_right" valueReference="6" description="FCL output v_right, RANGE -5 .. 20" causality="output" variability="continuous" initial="calculated">
      <Real min="-5.0" max="20.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
