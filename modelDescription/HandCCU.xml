<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HandCCU" guid="{3d092cda-fad8-9828-4188-c14e942f6f0c}" description="Central control unit of the HEMS hand exoskeleton: force feedforward from the fingertip sensors to the tendon force commands, with saturation and a latched safety stop on a joint limit" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HandCCU" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="HandJoint">
      <Enumeration>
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
    <ScalarVariable name="gain" valueReference="0" description="Feedforward gain: tendon force command per newton of fingertip sensor force" causality="parameter" variability="tunable">
      <Real unit="1" min="0.0" max="100.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="max_tendon_force" valueReference="1" description="Saturation of each tendon force command" causality="parameter" variability="tunable">
      <Real declaredType="Force" unit="N" min="0.0" max="1000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tip_sensor_force[1]" valueReference="2" description="Fingertip force sensor reading, thumb (from Hand.fmu tip_sensor_force[1])" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tip_sensor_force[2]" valueReference="3" description="Fingertip force sensor reading, index (from Hand.fmu tip_sensor_force[2])" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="tip_sensor_force[3]" valueReference="4" description="Fingertip force sensor reading, middle (from Hand.fmu tip_sensor_force[3])" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="tip_sensor_force[4]" valueReference="5" description="Fingertip force sensor reading, ring (from Hand.fmu tip_sensor_force[4])" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tip_sensor_force[5]" valueReference="6" description="Fingertip force sensor reading, little (from Hand.fmu tip_sensor_force[5])" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="tendon_force_command[1]" valueReference="7" description="Tendon force command to the SMA actuator, thumb (to Hand.fmu tendon_force_command[1])" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="tendon_force_command[2]" valueReference="8" description="Tendon force command to the SMA actuator, index (to Hand.fmu tendon_force_command[2])" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tendon_force_command[3]" valueReference="9" description="Tendon force command to the SMA actuator, middle (to Hand.fmu tendon_force_command[3])" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tendon_force_command[4]" valueReference="10" description="Tendon force command to the SMA actuator, ring (to Hand.fmu tendon_force_command[4])" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="tendon_force_command[5]" valueReference="11" description="Tendon force command to the SMA actuator, little (to Hand.fmu tendon_force_command[5])" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="stop_on_limit" valueReference="0" description="Latch a safety stop when any joint reaches its limit" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="enable" valueReference="1" description="Controller enabled; false commands zero, a rising edge clears a safety stop" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="limit_active[1]" valueReference="2" description="Joint CMC1.1 is at its limit (from Hand.fmu limit_active[1])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="limit_active[2]" valueReference="3" description="Joint CMC1.2 is at its limit (from Hand.fmu limit_active[2])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="limit_active[3]" valueReference="4" description="Joint MCP1.1 is at its limit (from Hand.fmu limit_active[3])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="limit_active[4]" valueReference="5" description="Joint MCP1.2 is at its limit (from Hand.fmu limit_active[4])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="limit_active[5]" valueReference="6" description="Joint IP1 is at its limit (from Hand.fmu limit_active[5])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="limit_active[6]" valueReference="7" description="Joint MCP2.1 is at its limit (from Hand.fmu limit_active[6])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="limit_active[7]" valueReference="8" description="Joint MCP2.2 is at its limit (from Hand.fmu limit_active[7])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="limit_active[8]" valueReference="9" description="Joint PIP2 is at its limit (from Hand.fmu limit_active[8])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="limit_active[9]" valueReference="10" description="Joint DIP2 is at its limit (from Hand.fmu limit_active[9])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="limit_active[10]" valueReference="11" description="Joint MCP3.1 is at its limit (from Hand.fmu limit_active[10])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="limit_active[11]" valueReference="12" description="Joint MCP3.2 is at its limit (from Hand.fmu limit_active[11])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="limit_active[12]" valueReference="13" description="Joint PIP3 is at its limit (from Hand.fmu limit_active[12])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="limit_active[13]" valueReference="14" description="Joint DIP3 is at its limit (from Hand.fmu limit_active[13])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="limit_active[14]" valueReference="15" description="Joint MCP4.1 is at its limit (from Hand.fmu limit_active[14])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="limit_active[15]" valueReference="16" description="Joint MCP4.2 is at its limit (from Hand.fmu limit_active[15])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="limit_active[16]" valueReference="17" description="Joint PIP4 is at its limit (from Hand.fmu limit_active[16])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="limit_active[17]" valueReference="18" description="Joint DIP4 is at its limit (from Hand.fmu limit_active[17])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="limit_active[18]" valueReference="19" description="Joint IMC45 is at its limit (from Hand.fmu limit_active[18])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="limit_active[19]" valueReference="20" description="Joint MCP5.1 is at its limit (from Hand.fmu limit_active[19])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="limit_active[20]" valueReference="21" description="Joint MCP5.2 is at its limit (from Hand.fmu limit_active[20])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="limit_active[21]" valueReference="22" description="Joint PIP5 is at its limit (from Hand.fmu limit_active[21])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="limit_active[22]" valueReference="23" description="Joint DIP5 is at its limit (from Hand.fmu limit_active[22])" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="safety_stop" valueReference="24" description="Safety stop latched: all tendon force commands are zero" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="stop_joint" valueReference="0" description="Joint (Table IV order) whose limit latched the safety stop (none: no stop)" causality="output" variability="discrete">
      <Enumeration declaredType="HandJoint" min="0" max="22"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="saturated[1]" valueReference="25" description="Command of the thumb tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="saturated[2]" valueReference="26" description="Command of the index tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="saturated[3]" valueReference="27" description="Command of the middle tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="saturated[4]" valueReference="28" description="Command of the ring tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="saturated[5]" valueReference="29" description="Command of the little tendon is clamped at max_tendon_force" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
