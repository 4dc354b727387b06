<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Robot" guid="{8db8aa48-da49-a34c-23b8-524e34c60390}" description="The complete wheeled mobile robot with fuzzy navigation (paper figs 1, 15-17)" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Robot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="target_x" valueReference="3" description="Target x (read at each control period&apos;s start, so a master can move it)" causality="input" variability="continuous">
      <Real start="300.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="target_y" valueReference="4" description="Target y (read at each control period&apos;s start)" causality="input" variability="continuous">
      <Real start="200.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="wheel_base" valueReference="5" description="Distance between the wheels, l" causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="radius" valueReference="6" description="Body radius (collisions)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="sensor_range" valueReference="7" description="Ray range" causality="parameter" variability="fixed" initial="exact">
      <Real start="30.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="obstacles" valueReference="8" description="Segment obstacles &quot;x1 y1 x2 y2; ...&quot; in cm (default: fig 16)" causality="parameter" variability="fixed" initial="exact">
      <String start="60.0 10.0 70.0 150.0; 190.0 40.0 180.0 250.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="rules" valueReference="9" description="Navigation rules: FCL text, or a file name (relative names are in resources/)" causality="parameter" variability="fixed" initial="exact">
      <String start="navigation.fcl"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="max_wheel_speed" valueReference="10" description="Wheel speeds are clamped to plus or minus this" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="side_hold" valueReference="11" description="Sensor memory: side rays hold their closest reading for this much wheel travel" causality="parameter" variability="fixed" initial="exact">
      <Real start="35.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="front_hold" valueReference="12" description="Sensor memory: hold distance of the front ray" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="release" valueReference="13" description="Sensor memory: cm of reading regained per cm of travel after the hold" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="control_period" valueReference="14" description="Fixed period of the controller (the scenario dt); a communication step advances in whole periods, and a communication point inside one integrates the held wheel speeds up to it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" unit="s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="x" valueReference="15" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="y" valueReference="16" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="theta" valueReference="17" description="Heading, from +y, clockwise positive, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="dx" valueReference="18" description="dx/dt during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="dy" valueReference="19" description="dy/dt during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="dtheta" valueReference="20" description="dtheta/dt = (v_left - v_right)/wheel_base during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="e_left" valueReference="21" description="Live left ray (theta - 30 deg) at the last step&apos;s start" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="e_front" valueReference="22" description="Live front ray at the last step&apos;s start" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="e_right" valueReference="23" description="Live right ray (theta + 30 deg) at the last step&apos;s start" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="m_left" valueReference="24" description="Left reading after the sensor memory (controller input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="m_front" valueReference="25" description="Front reading after the sensor memory" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="m_right" valueReference="26" description="Right reading after the sensor memory" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="delta_d" valueReference="27" description="Distance to the target at the last step&apos;s start" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="delta_theta" valueReference="28" description="Heading error at the last step&apos;s start" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="v_left" valueReference="29" description="Left wheel speed applied during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="v_right" valueReference="30" description="Right wheel speed applied during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="arrived" valueReference="31" description="The centre has been within 5 cm of the target (latches; the robot then stops)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="arrival_time" valueReference="32" description="Simulated time of arrival, a multiple of control_period whatever the communication step; -1 until arrived is true" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="collisions" valueReference="33" description="Collision events so far (a contact lasting several steps counts once)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="min_clearance" valueReference="34" description="Smallest body-to-obstacle distance so far (+inf without obstacles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="path_length" valueReference="35" description="Distance travelled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
