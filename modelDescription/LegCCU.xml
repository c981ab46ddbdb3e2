<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LegCCU" guid="{d25d4d5c-fc2e-6113-baea-4f32010bb306}" description="Central control unit of the STAMAS leg device: exercise level to commanded elastic-band force, with a latched safety stop on joint limits, broken joints and device torques over a threshold" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LegCCU" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="StopReason">
      <Enumeration>
        <Item name="none" value="0" description="No safety stop"/>
        <Item name="limit" value="1" description="A joint reached its range-of-motion limit"/>
        <Item name="break" value="2" description="A joint broke"/>
        <Item name="torque" value="3" description="A device torque exceeded its threshold"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LegJoint">
      <Enumeration>
        <Item name="none" value="0" description="No joint"/>
        <Item name="hip_adduction" value="1" description="Leg joint 1 (hip_adduction, Table I order)"/>
        <Item name="hip_rotation" value="2" description="Leg joint 2 (hip_rotation, Table I order)"/>
        <Item name="hip_flexion" value="3" description="Leg joint 3 (hip_flexion, Table I order)"/>
        <Item name="knee_flexion" value="4" description="Leg joint 4 (knee_flexion, Table I order)"/>
        <Item name="ankle_adduction" value="5" description="Leg joint 5 (ankle_adduction, Table I order)"/>
        <Item name="ankle_flexion" value="6" description="Leg joint 6 (ankle_flexion, Table I order)"/>
        <Item name="ankle_rotation" value="7" description="Leg joint 7 (ankle_rotation, Table I order)"/>
        <Item name="toe_flexion" value="8" description="Leg joint 8 (toe_flexion, Table I order)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: limits reached, joints broken, safety stops"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Discard"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every FMI function call: a call trace, sent only while named in fmi2SetDebugLogging"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1E-6" stepSize="1E-2"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="max_band_force" valueReference="0" description="Largest band force the CCU commands at any level (the device&apos;s rating)" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="level_force[1]" valueReference="1" description="Commanded band force at exercise level 1" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="level_force[2]" valueReference="2" description="Commanded band force at exercise level 2" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="level_force[3]" valueReference="3" description="Commanded band force at exercise level 3" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="torque_threshold[1]" valueReference="4" description="Safety stop when |tau_device[1]| exceeds this torque (joint 1)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="torque_threshold[2]" valueReference="5" description="Safety stop when |tau_device[2]| exceeds this torque (joint 2)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="torque_threshold[3]" valueReference="6" description="Safety stop when |tau_device[3]| exceeds this torque (joint 3)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="torque_threshold[4]" valueReference="7" description="Safety stop when |tau_device[4]| exceeds this torque (joint 4)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="9.99E1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="torque_threshold[5]" valueReference="8" description="Safety stop when |tau_device[5]| exceeds this torque (joint 5)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="75.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="torque_threshold[6]" valueReference="9" description="Safety stop when |tau_device[6]| exceeds this torque (joint 6)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="75.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="torque_threshold[7]" valueReference="10" description="Safety stop when |tau_device[7]| exceeds this torque (joint 7)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="75.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="torque_threshold[8]" valueReference="11" description="Safety stop when |tau_device[8]| exceeds this torque (joint 8)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tau_device[1]" valueReference="12" description="Device torque at joint 1, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="tau_device[2]" valueReference="13" description="Device torque at joint 2, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="tau_device[3]" valueReference="14" description="Device torque at joint 3, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="tau_device[4]" valueReference="15" description="Device torque at joint 4, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="tau_device[5]" valueReference="16" description="Device torque at joint 5, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="tau_device[6]" valueReference="17" description="Device torque at joint 6, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tau_device[7]" valueReference="18" description="Device torque at joint 7, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="tau_device[8]" valueReference="19" description="Device torque at joint 8, from the leg" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="band_force_command" valueReference="20" description="Commanded compression force of the elastic band (SEBS)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="exercise_level" valueReference="0" description="Exercise level: 0 off, 1..3 (0 also releases a latched safety stop)" causality="input" variability="discrete">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="stop_reason" valueReference="1" description="Why the safety stop latched" causality="output" variability="discrete">
      <Enumeration declaredType="StopReason" min="0" max="3"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="stop_joint" valueReference="2" description="Joint that caused the safety stop (none: no stop)" causality="output" variability="discrete">
      <Enumeration declaredType="LegJoint" min="0" max="8"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="safety_enabled" valueReference="0" description="Enables the safety stop" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="stop_on_limit" valueReference="1" description="Stop when a joint reports its range-of-motion limit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="stop_on_break" valueReference="2" description="Stop when a joint reports broken" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="limit_active[1]" valueReference="3" description="Joint 1 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="limit_active[2]" valueReference="4" description="Joint 2 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="limit_active[3]" valueReference="5" description="Joint 3 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="limit_active[4]" valueReference="6" description="Joint 4 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="limit_active[5]" valueReference="7" description="Joint 5 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="limit_active[6]" valueReference="8" description="Joint 6 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="limit_active[7]" valueReference="9" description="Joint 7 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="limit_active[8]" valueReference="10" description="Joint 8 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="broken[1]" valueReference="11" description="Joint 1 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="broken[2]" valueReference="12" description="Joint 2 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="broken[3]" valueReference="13" description="Joint 3 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="broken[4]" valueReference="14" description="Joint 4 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="broken[5]" valueReference="15" description="Joint 5 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="broken[6]" valueReference="16" description="Joint 6 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="broken[7]" valueReference="17" description="Joint 7 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="broken[8]" valueReference="18" description="Joint 8 is broken (from the leg)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="safety_stop" valueReference="19" description="The safety stop is latched: the band force command is 0" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="44" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
