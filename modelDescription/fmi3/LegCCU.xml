<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="LegCCU" instantiationToken="{de40851e-91ba-a202-dab1-1fb4439a52c8}" description="Central control unit of the STAMAS leg device: exercise level to commanded elastic-band force, with a latched safety stop on joint limits, broken joints and device torques over a threshold" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi3 0.2.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="LegCCU" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <EnumerationType name="StopReason">
      <Item name="none" value="0" description="No safety stop"/>
      <Item name="limit" value="1" description="A joint reached its range-of-motion limit"/>
      <Item name="break" value="2" description="A joint broke"/>
      <Item name="torque" value="3" description="A device torque exceeded its threshold"/>
    </EnumerationType>
    <EnumerationType name="LegJoint">
      <Item name="none" value="0" description="No joint"/>
      <Item name="hip_adduction" value="1" description="Leg joint 1 (hip_adduction, Table I order)"/>
      <Item name="hip_rotation" value="2" description="Leg joint 2 (hip_rotation, Table I order)"/>
      <Item name="hip_flexion" value="3" description="Leg joint 3 (hip_flexion, Table I order)"/>
      <Item name="knee_flexion" value="4" description="Leg joint 4 (knee_flexion, Table I order)"/>
      <Item name="ankle_adduction" value="5" description="Leg joint 5 (ankle_adduction, Table I order)"/>
      <Item name="ankle_flexion" value="6" description="Leg joint 6 (ankle_flexion, Table I order)"/>
      <Item name="ankle_rotation" value="7" description="Leg joint 7 (ankle_rotation, Table I order)"/>
      <Item name="toe_flexion" value="8" description="Leg joint 8 (toe_flexion, Table I order)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: limits reached, joints broken, safety stops"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Discard"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Every FMI function call: a call trace, sent only while named in fmi3SetDebugLogging"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1E-6" stepSize="1E-2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="max_band_force" valueReference="1" description="Largest band force the CCU commands at any level (the device&apos;s rating)" causality="parameter" variability="fixed" declaredType="Force" unit="N" min="0.0" max="10000.0" start="150.0"/>
    <Float64 name="level_force" valueReference="2" description="level_force[1]: Commanded band force at exercise level 1; level_force[2]: Commanded band force at exercise level 2; level_force[3]: Commanded band force at exercise level 3" causality="parameter" variability="fixed" declaredType="Force" unit="N" min="0.0" max="500.0" start="40.0 50.0 60.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="torque_threshold" valueReference="3" description="torque_threshold[1]: Safety stop when |tau_device[1]| exceeds this torque (joint 1); torque_threshold[2]: Safety stop when |tau_device[2]| exceeds this torque (joint 2); torque_threshold[3]: Safety stop when |tau_device[3]| exceeds this torque (joint 3); torque_threshold[4]: Safety stop when |tau_device[4]| exceeds this torque (joint 4); torque_threshold[5]: Safety stop when |tau_device[5]| exceeds this torque (joint 5); torque_threshold[6]: Safety stop when |tau_device[6]| exceeds this torque (joint 6); torque_threshold[7]: Safety stop when |tau_device[7]| exceeds this torque (joint 7); torque_threshold[8]: Safety stop when |tau_device[8]| exceeds this torque (joint 8)" causality="parameter" variability="tunable" declaredType="Torque" unit="N.m" min="0.0" max="1000.0" start="100.0 100.0 100.0 9.99E1 75.0 75.0 75.0 15.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_device" valueReference="4" description="tau_device[1]: Device torque at joint 1, from the leg; tau_device[2]: Device torque at joint 2, from the leg; tau_device[3]: Device torque at joint 3, from the leg; tau_device[4]: Device torque at joint 4, from the leg; tau_device[5]: Device torque at joint 5, from the leg; tau_device[6]: Device torque at joint 6, from the leg; tau_device[7]: Device torque at joint 7, from the leg; tau_device[8]: Device torque at joint 8, from the leg" causality="input" variability="continuous" declaredType="Torque" unit="N.m" min="-100000.0" max="100000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="band_force_command" valueReference="5" description="Commanded compression force of the elastic band (SEBS)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Int32 name="exercise_level" valueReference="6" description="Exercise level: 0 off, 1..3 (0 also releases a latched safety stop)" causality="input" variability="discrete" min="0" max="3" start="0"/>
    <Enumeration name="stop_reason" valueReference="7" description="Why the safety stop latched" causality="output" variability="discrete" declaredType="StopReason" min="0" max="3"/>
    <Enumeration name="stop_joint" valueReference="8" description="Joint that caused the safety stop (none: no stop)" causality="output" variability="discrete" declaredType="LegJoint" min="0" max="8"/>
    <Boolean name="safety_enabled" valueReference="9" description="Enables the safety stop" causality="parameter" variability="tunable" start="true"/>
    <Boolean name="stop_on_limit" valueReference="10" description="Stop when a joint reports its range-of-motion limit" causality="parameter" variability="tunable" start="true"/>
    <Boolean name="stop_on_break" valueReference="11" description="Stop when a joint reports broken" causality="parameter" variability="tunable" start="true"/>
    <Boolean name="limit_active" valueReference="12" description="limit_active[1]: Joint 1 is at its range-of-motion limit (from the leg); limit_active[2]: Joint 2 is at its range-of-motion limit (from the leg); limit_active[3]: Joint 3 is at its range-of-motion limit (from the leg); limit_active[4]: Joint 4 is at its range-of-motion limit (from the leg); limit_active[5]: Joint 5 is at its range-of-motion limit (from the leg); limit_active[6]: Joint 6 is at its range-of-motion limit (from the leg); limit_active[7]: Joint 7 is at its range-of-motion limit (from the leg); limit_active[8]: Joint 8 is at its range-of-motion limit (from the leg)" causality="input" variability="discrete" start="false false false false false false false false">
      <Dimension start="8"/>
    </Boolean>
    <Boolean name="broken" valueReference="13" description="broken[1]: Joint 1 is broken (from the leg); broken[2]: Joint 2 is broken (from the leg); broken[3]: Joint 3 is broken (from the leg); broken[4]: Joint 4 is broken (from the leg); broken[5]: Joint 5 is broken (from the leg); broken[6]: Joint 6 is broken (from the leg); broken[7]: Joint 7 is broken (from the leg); broken[8]: Joint 8 is broken (from the leg)" causality="input" variability="discrete" start="false false false false false false false false">
      <Dimension start="8"/>
    </Boolean>
    <Boolean name="safety_stop" valueReference="14" description="The safety stop is latched: the band force command is 0" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="14"/>
  </ModelStructure>
</fmiModelDescription>
