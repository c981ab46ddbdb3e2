<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HandCCU" instantiationToken="{81677e2f-1b26-a622-6de8-cdcfd7ff4582}" description="Central control unit of the HEMS hand exoskeleton: force feedforward from the fingertip sensors to the tendon force commands, with saturation and a latched safety stop on a joint limit" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi3 0.2.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HandCCU" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <EnumerationType name="HandJoint">
      <Item name="none" value="0" description="No joint: no safety stop latched"/>
      <Item name="CMC1.1" value="1" description="Joint CMC1.1 (Table IV order 1)"/>
      <Item name="CMC1.2" value="2" description="Joint CMC1.2 (Table IV order 2)"/>
      <Item name="MCP1.1" value="3" description="Joint MCP1.1 (Table IV order 3)"/>
      <Item name="MCP1.2" value="4" description="Joint MCP1.2 (Table IV order 4)"/>
      <Item name="IP1" value="5" description="Joint IP1 (Table IV order 5)"/>
      <Item name="MCP2.1" value="6" description="Joint MCP2.1 (Table IV order 6)"/>
      <Item name="MCP2.2" value="7" description="Joint MCP2.2 (Table IV order 7)"/>
      <Item name="PIP2" value="8" description="Joint PIP2 (Table IV order 8)"/>
      <Item name="DIP2" value="9" description="Joint DIP2 (Table IV order 9)"/>
      <Item name="MCP3.1" value="10" description="Joint MCP3.1 (Table IV order 10)"/>
      <Item name="MCP3.2" value="11" description="Joint MCP3.2 (Table IV order 11)"/>
      <Item name="PIP3" value="12" description="Joint PIP3 (Table IV order 12)"/>
      <Item name="DIP3" value="13" description="Joint DIP3 (Table IV order 13)"/>
      <Item name="MCP4.1" value="14" description="Joint MCP4.1 (Table IV order 14)"/>
      <Item name="MCP4.2" value="15" description="Joint MCP4.2 (Table IV order 15)"/>
      <Item name="PIP4" value="16" description="Joint PIP4 (Table IV order 16)"/>
      <Item name="DIP4" value="17" description="Joint DIP4 (Table IV order 17)"/>
      <Item name="IMC45" value="18" description="Joint IMC45 (Table IV order 18)"/>
      <Item name="MCP5.1" value="19" description="Joint MCP5.1 (Table IV order 19)"/>
      <Item name="MCP5.2" value="20" description="Joint MCP5.2 (Table IV order 20)"/>
      <Item name="PIP5" value="21" description="Joint PIP5 (Table IV order 21)"/>
      <Item name="DIP5" value="22" description="Joint DIP5 (Table IV order 22)"/>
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
    <Float64 name="gain" valueReference="1" description="Feedforward gain: tendon force command per newton of fingertip sensor force" causality="parameter" variability="tunable" unit="1" min="0.0" max="100.0" start="3.0"/>
    <Float64 name="max_tendon_force" valueReference="2" description="Saturation of each tendon force command" causality="parameter" variability="tunable" declaredType="Force" unit="N" min="0.0" max="1000.0" start="250.0"/>
    <Float64 name="tip_sensor_force" valueReference="3" description="tip_sensor_force[1]: Fingertip force sensor reading, thumb (from Hand.fmu tip_sensor_force[1]); tip_sensor_force[2]: Fingertip force sensor reading, index (from Hand.fmu tip_sensor_force[2]); tip_sensor_force[3]: Fingertip force sensor reading, middle (from Hand.fmu tip_sensor_force[3]); tip_sensor_force[4]: Fingertip force sensor reading, ring (from Hand.fmu tip_sensor_force[4]); tip_sensor_force[5]: Fingertip force sensor reading, little (from Hand.fmu tip_sensor_force[5])" causality="input" variability="continuous" declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0 0.0 0.0 0.0 0.0">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="tendon_force_command" valueReference="4" description="tendon_force_command[1]: Tendon force command to the SMA actuator, thumb (to Hand.fmu tendon_force_command[1]); tendon_force_command[2]: Tendon force command to the SMA actuator, index (to Hand.fmu tendon_force_command[2]); tendon_force_command[3]: Tendon force command to the SMA actuator, middle (to Hand.fmu tendon_force_command[3]); tendon_force_command[4]: Tendon force command to the SMA actuator, ring (to Hand.fmu tendon_force_command[4]); tendon_force_command[5]: Tendon force command to the SMA actuator, little (to Hand.fmu tendon_force_command[5])" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="5"/>
    </Float64>
    <Boolean name="stop_on_limit" valueReference="5" description="Latch a safety stop when any joint reaches its limit" causality="parameter" variability="tunable" start="true"/>
    <Boolean name="enable" valueReference="6" description="Controller enabled; false commands zero, a rising edge clears a safety stop" causality="input" variability="discrete" start="true"/>
    <Boolean name="limit_active" valueReference="7" description="limit_active[1]: Joint CMC1.1 is at its limit (from Hand.fmu limit_active[1]); limit_active[2]: Joint CMC1.2 is at its limit (from Hand.fmu limit_active[2]); limit_active[3]: Joint MCP1.1 is at its limit (from Hand.fmu limit_active[3]); limit_active[4]: Joint MCP1.2 is at its limit (from Hand.fmu limit_active[4]); limit_active[5]: Joint IP1 is at its limit (from Hand.fmu limit_active[5]); limit_active[6]: Joint MCP2.1 is at its limit (from Hand.fmu limit_active[6]); limit_active[7]: Joint MCP2.2 is at its limit (from Hand.fmu limit_active[7]); limit_active[8]: Joint PIP2 is at its limit (from Hand.fmu limit_active[8]); limit_active[9]: Joint DIP2 is at its limit (from Hand.fmu limit_active[9]); limit_active[10]: Joint MCP3.1 is at its limit (from Hand.fmu limit_active[10]); limit_active[11]: Joint MCP3.2 is at its limit (from Hand.fmu limit_active[11]); limit_active[12]: Joint PIP3 is at its limit (from Hand.fmu limit_active[12]); limit_active[13]: Joint DIP3 is at its limit (from Hand.fmu limit_active[13]); limit_active[14]: Joint MCP4.1 is at its limit (from Hand.fmu limit_active[14]); limit_active[15]: Joint MCP4.2 is at its limit (from Hand.fmu limit_active[15]); limit_active[16]: Joint PIP4 is at its limit (from Hand.fmu limit_active[16]); limit_active[17]: Joint DIP4 is at its limit (from Hand.fmu limit_active[17]); limit_active[18]: Joint IMC45 is at its limit (from Hand.fmu limit_active[18]); limit_active[19]: Joint MCP5.1 is at its limit (from Hand.fmu limit_active[19]); limit_active[20]: Joint MCP5.2 is at its limit (from Hand.fmu limit_active[20]); limit_active[21]: Joint PIP5 is at its limit (from Hand.fmu limit_active[21]); limit_active[22]: Joint DIP5 is at its limit (from Hand.fmu limit_active[22])" causality="input" variability="discrete" start="false false false false false false false false false false false false false false false false false false false false false false">
      <Dimension start="22"/>
    </Boolean>
    <Boolean name="safety_stop" valueReference="8" description="Safety stop latched: all tendon force commands are zero" causality="output" variability="discrete"/>
    <Enumeration name="stop_joint" valueReference="9" description="Joint (Table IV order) whose limit latched the safety stop (none: no stop)" causality="output" variability="discrete" declaredType="HandJoint" min="0" max="22"/>
    <Boolean name="saturated" valueReference="10" description="saturated[1]: Command of the thumb tendon is clamped at max_tendon_force; saturated[2]: Command of the index tendon is clamped at max_tendon_force; saturated[3]: Command of the middle tendon is clamped at max_tendon_force; saturated[4]: Command of the ring tendon is clamped at max_tendon_force; saturated[5]: Command of the little tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Dimension start="5"/>
    </Boolean>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
  </ModelStructure>
</fmiModelDescription>
