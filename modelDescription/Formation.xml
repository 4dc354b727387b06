<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Formation" guid="{6f0f3926-612a-1947-2f84-d1b55a3905bc}" description="Leader-follower formation (paper section 4.3, fig 19)" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="target_x" valueReference="0" description="Target of the leader, x" causality="parameter" variability="fixed" initial="exact">
      <Real start="400.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="target_y" valueReference="1" description="Target of the leader, y" causality="parameter" variability="fixed" initial="exact">
      <Real start="200.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="obstacles" valueReference="2" description="Segment obstacles &quot;x1 y1 x2 y2; ...&quot; in cm (default: fig 19)" causality="parameter" variability="fixed" initial="exact">
      <String start="100.0 -20.0 110.0 130.0; 260.0 60.0 250.0 250.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="formation_error" valueReference="3" description="RMS over the followers of the distance to their slot (eq. 5), now" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="leader.x0" valueReference="4" description="Start x" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="leader.y0" valueReference="5" description="Start y" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="leader.theta0" valueReference="6" description="Start heading, from +y, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="leader.x" valueReference="7" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="leader.y" valueReference="8" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="leader.theta" valueReference="9" description="Heading, from +y, clockwise positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="leader.v_left" valueReference="10" description="Left wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="leader.v_right" valueReference="11" description="Right wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="leader.arrived" valueReference="12" description="Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="leader.collisions" valueReference="13" description="Collision events so far (obstacles and robots)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="follower1.x0" valueReference="14" description="Start x" causality="parameter" variability="fixed" initial="exact">
      <Real start="25.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="follower1.y0" valueReference="15" description="Start y" causality="parameter" variability="fixed" initial="exact">
      <Real start="-43.30127" unit="cm"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="follower1.theta0" valueReference="16" description="Start heading, from +y, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="follower1.distance" valueReference="17" description="Slot distance d from leader (eq. 5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="50.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="follower1.bearing" valueReference="18" description="Slot bearing beta from leader&apos;s heading, clockwise positive" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.6179938779914944" unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="follower1.x" valueReference="19" description="Position x" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="follower1.y" valueReference="20" description="Position y" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="follower1.theta" valueReference="21" description="Heading, from +y, clockwise positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="follower1.v_left" valueReference="22" description="Left wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="follower1.v_right" valueReference="23" description="Right wheel speed during the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="follower1.arrived" valueReference="24" description="Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="follower1.collisions" valueReference="25" description="Collision events so far (obstacles and robots)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="follower1.mode" valueReference="26" description="Active controller: 1 = C1 formation keeping, 2 = C2 avoidance" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="follower1.error" valueReference="27" description="Distance to the slot (eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
