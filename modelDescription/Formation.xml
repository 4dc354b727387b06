<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Formation" guid="{53b47483-0f52-e486-c719-78edfb20dd96}" description="Leader-follower formation (paper section 4.3, fig 19)" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Formation" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="target_x" valueReference="0" description="Target of the leader, x (read at each control period&apos;s start, so a master can move it)" causality="input" variability="continuous">
      <Real start="400.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="target_y" valueReference="1" description="Target of the leader, y (read at each control period&apos;s start)" causality="input" variability="continuous">
      <Real start="200.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="obstacles" valueReference="2" description="Segment obstacles &quot;x1 y1 x2 y2; ...&quot; in cm (default: fig 19)" causality="parameter" variability="fixed" initial="exact">
      <String start="100.0 -20.0 110.0 130.0; 260.0 60.0 250.0 250.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="control_period" valueReference="3" description="Fixed period of the controller (the scenario dt); a communication step advances in whole periods, and a communication point inside one integrates the held wheel speeds up to it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" unit="s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rules" valueReference="4" description="Navigation rules of every robot: FCL text, or a file name (relative names are in resources/)" causality="parameter" variability="fixed" initial="exact">
      <String start="navigation.fcl"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="formation_rules" valueReference="5" description="The followers&apos; formation-keeping rules (C1): FCL text, or a file name (relative names are in resources/)" causality="parameter" variability="fixed" initial="exact">
      <String start="formation.fcl"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="formation_error" valueReference="6" description="RMS over the followers of the distance to their slot (eq. 5), now" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="arrived" valueReference="7" description="Every robot has arrived (latches; the formation then stops)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="arrival_time" valueReference="8" description="Simulated time at which the last robot arrived, a multiple of control_period whatever the communication step; -1 until arrived is true" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="leader.x0" valueReference="9" description="Start x" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="leader.y0" valueReference="10" description="Start y" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="leader.theta0" valueReference="11" description="Start heading, from +y, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="leader.x" valueReference="12" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="leader.y" valueReference="13" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="leader.theta" valueReference="14" description="Heading, from +y, clockwise positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="leader.v_left" valueReference="15" description="Left wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="leader.v_right" valueReference="16" description="Right wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="leader.arrived" valueReference="17" description="Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="leader.collisions" valueReference="18" description="Collision events so far (obstacles and robots)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="leader.arrival_time" valueReference="19" description="Simulated time of arrival, a multiple of control_period whatever the communication step; -1 until arrived is true" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="follower[1].x0" valueReference="20" description="Start x" causality="parameter" variability="fixed" initial="exact">
      <Real start="25.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="follower[1].y0" valueReference="21" description="Start y" causality="parameter" variability="fixed" initial="exact">
      <Real start="-43.30127" unit="cm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="follower[1].theta0" valueReference="22" description="Start heading, from +y, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="follower[1].offset.distance" valueReference="23" description="Slot distance d from leader (eq. 5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="50.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="follower[1].offset.bearing" valueReference="24" description="Slot bearing beta from leader&apos;s heading, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.6179938779914944" unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="follower[1].x" valueReference="25" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="follower[1].y" valueReference="26" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="follower[1].theta" valueReference="27" description="Heading, from +y, clockwise positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="follower[1].v_left" valueReference="28" description="Left wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="follower[1].v_right" valueReference="29" description="Right wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="follower[1].arrived" valueReference="30" description="Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="follower[1].collisions" valueReference="31" description="Collision events so far (obstacles and robots)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="follower[1].arrival_time" valueReference="32" description="Simulated time of arrival, a multiple of control_period whatever the communication step; -1 until arrived is true" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="follower[1].mode" valueReference="33" description="Active controller: 1 = C1 formation keeping, 2 = C2 avoidance" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="follower[1].error" valueReference="34" description="Distance to the slot (eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
