<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Kinematics" guid="{de917cbe-5f41-c96e-e72d-4ede75c6b692}" description="Differential-drive kinematics (WMRD block): wheel speeds in, pose out" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Kinematics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="x0" valueReference="0" description="Start x" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y0" valueReference="1" description="Start y" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="theta0" valueReference="2" description="Start heading, from +y, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheel_base" valueReference="3" description="Distance between the wheels, l" causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="max_wheel_speed" valueReference="4" description="Wheel speeds are clamped to plus or minus this" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="v_left" valueReference="5" description="Left wheel speed" causality="input" variability="continuous">
      <Real start="0.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="v_right" valueReference="6" description="Right wheel speed" causality="input" variability="continuous">
      <Real start="0.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x" valueReference="7" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="y" valueReference="8" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="theta" valueReference="9" description="Heading, from +y, clockwise positive, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="dx" valueReference="10" description="dx/dt = v sin(theta), v = (v_left + v_right)/2 after clamping" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="dy" valueReference="11" description="dy/dt = v cos(theta)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="dtheta" valueReference="12" description="dtheta/dt = (v_left - v_right)/wheel_base after clamping" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="6 7" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="6 7" dependenciesKind="dependent dependent"/>
      <Unknown index="13" dependencies="6 7" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
