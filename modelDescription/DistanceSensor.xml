<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DistanceSensor" guid="{12692d12-1cd7-34ff-9386-856ef0d9357a}" description="Three distance rays against segment obstacles, with the sensor memory" author="The wmr-fuzzy developers" version="0.1.0" copyright="Copyright (c) 2026 The wmr-fuzzy developers" license="MIT OR Apache-2.0" generationTool="wmr-fuzzy fmu-pack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DistanceSensor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="obstacles" valueReference="0" description="Segment obstacles &quot;x1 y1 x2 y2; ...&quot; in cm (default: fig 16)" causality="parameter" variability="fixed" initial="exact">
      <String start="60.0 10.0 70.0 150.0; 190.0 40.0 180.0 250.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="sensor_range" valueReference="1" description="Ray range; a ray that hits nothing reads this" causality="parameter" variability="fixed" initial="exact">
      <Real start="30.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="side_hold" valueReference="2" description="Sensor memory: side rays hold their closest reading for this much wheel travel" causality="parameter" variability="fixed" initial="exact">
      <Real start="35.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="front_hold" valueReference="3" description="Sensor memory: hold distance of the front ray" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="release" valueReference="4" description="Sensor memory: cm of reading regained per cm of travel after the hold" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x" valueReference="5" description="Robot x" causality="input" variability="continuous">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="y" valueReference="6" description="Robot y" causality="input" variability="continuous">
      <Real start="0.0" unit="cm"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="theta" valueReference="7" description="Robot heading, from +y, clockwise positive" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v_left" valueReference="8" description="Left wheel speed over the coming step (wheel travel drives the memory)" causality="input" variability="continuous">
      <Real start="0.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="v_right" valueReference="9" description="Right wheel speed over the coming step" causality="input" variability="continuous">
      <Real start="0.0" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="e_left" valueReference="10" description="Live distance along the left ray (theta - 30 deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="e_front" valueReference="11" description="Live distance along the front ray" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="e_right" valueReference="12" description="Live distance along the right ray (theta + 30 deg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="m_left" valueReference="13" description="Left reading after the sensor memory (the controller&apos;s input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="m_front" valueReference="14" description="Front reading after the sensor memory, lowered to the distance ahead of a side point in the body&apos;s swept corridor (the controller&apos;s input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="m_right" valueReference="15" description="Right reading after the sensor memory" causality="output" variability="continuous" initial="calculated">
      <Real unit="cm"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="collisions" valueReference="16" description="Collision events so far: communication points at which the body (default radius) touches an obstacle after not touching one" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="12" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="13" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="14" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="15" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="16" dependencies="6 7 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="17" dependencies="6 7" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
