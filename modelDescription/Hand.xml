<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Hand" guid="{9627fd29-145c-c3a8-cae0-88aa49879176}" description="Astronaut right hand (22 joints, Stillfried structure, Table IV) in the pressurised EVA glove with the HEMS tendon exoskeleton; quasi-static joint-torque balance integrated by RK4" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Hand" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="5.729577951308232E1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="5.729577951308232E1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="1E-3"/>
    </Unit>
    <Unit name="N.m/Pa">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Position">
      <Real quantity="Position" unit="m"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Pressure">
      <Real quantity="Pressure" unit="Pa" displayUnit="kPa"/>
    </SimpleType>
    <SimpleType name="RotationalStiffness">
      <Real quantity="RotationalSpringConstant" unit="N.m/rad"/>
    </SimpleType>
    <SimpleType name="RotationalDamping">
      <Real quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    </SimpleType>
    <SimpleType name="ParameterSet">
      <Enumeration>
        <Item name="anatomical" value="1" description="The shipped defaults: the paper&apos;s values and our sourced or placeholder values (fmu-hand/README.md)"/>
        <Item name="paper_fit" value="2" description="The tendon geometry fitted to the paper&apos;s outcomes (section IV-B and Fig. 12: the hand nearly closed at 180 N, no further change above it, the PIP falling back) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: tendon.bearing_height = 0.016, tendon.metacarpal_fraction = 0.6, tendon.tip_height = 0.005"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Scaling">
      <Enumeration>
        <Item name="explicit" value="1" description="The segments as their parameters give them (the Hand: hand_length)"/>
        <Item name="from_body" value="2" description="The segments from the body (the Hand: hand_length from body_height by the ANSUR II line)"/>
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
    <ScalarVariable name="q_start[1]" valueReference="0" description="Initial angle of CMC1.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0.0" max="1.285E0" start="5.236E-1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="q_start[2]" valueReference="1" description="Initial angle of CMC1.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.62E-1" max="3.63E-1" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="q_start[3]" valueReference="2" description="Initial angle of MCP1.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.84E-1" max="3.36E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="q_start[4]" valueReference="3" description="Initial angle of MCP1.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-8.05E-1" max="8.29E-1" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q_start[5]" valueReference="4" description="Initial angle of IP1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.82E-1" max="1.317E0" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="q_start[6]" valueReference="5" description="Initial angle of MCP2.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-8.09E-1" max="1.32E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="q_start[7]" valueReference="6" description="Initial angle of MCP2.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.56E-1" max="1.152E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="q_start[8]" valueReference="7" description="Initial angle of PIP2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.6E-2" max="2.048E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="q_start[9]" valueReference="8" description="Initial angle of DIP2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.97E-1" max="1.366E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="q_start[10]" valueReference="9" description="Initial angle of MCP3.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.97E-1" max="1.52E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="q_start[11]" valueReference="10" description="Initial angle of MCP3.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.99E-1" max="1.483E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="q_start[12]" valueReference="11" description="Initial angle of PIP3, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.26E-1" max="2.017E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q_start[13]" valueReference="12" description="Initial angle of DIP3, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.12E-1" max="1.515E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="q_start[14]" valueReference="13" description="Initial angle of MCP4.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.07E-1" max="2.5E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="q_start[15]" valueReference="14" description="Initial angle of MCP4.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.87E-1" max="1.536E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="q_start[16]" valueReference="15" description="Initial angle of PIP4, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.79E-1" max="1.98E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="q_start[17]" valueReference="16" description="Initial angle of DIP4, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.47E-1" max="1.281E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="q_start[18]" valueReference="17" description="Initial angle of IMC45, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0.0" max="5.03E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="q_start[19]" valueReference="18" description="Initial angle of MCP5.1, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.14E-1" max="1.06E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="q_start[20]" valueReference="19" description="Initial angle of MCP5.2, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-9.08E-1" max="1.659E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="q_start[21]" valueReference="20" description="Initial angle of PIP5, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.79E-1" max="1.796E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="q_start[22]" valueReference="21" description="Initial angle of DIP5, within its range of motion (Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.31E-1" max="1.376E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="q_relaxed[1]" valueReference="22" description="Relaxed angle of the glove at CMC1.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0.0" max="1.285E0" start="5.236E-1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="q_relaxed[2]" valueReference="23" description="Relaxed angle of the glove at CMC1.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.62E-1" max="3.63E-1" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="q_relaxed[3]" valueReference="24" description="Relaxed angle of the glove at MCP1.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.84E-1" max="3.36E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="q_relaxed[4]" valueReference="25" description="Relaxed angle of the glove at MCP1.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-8.05E-1" max="8.29E-1" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="q_relaxed[5]" valueReference="26" description="Relaxed angle of the glove at IP1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.82E-1" max="1.317E0" start="1.745E-1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="q_relaxed[6]" valueReference="27" description="Relaxed angle of the glove at MCP2.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-8.09E-1" max="1.32E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="q_relaxed[7]" valueReference="28" description="Relaxed angle of the glove at MCP2.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.56E-1" max="1.152E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="q_relaxed[8]" valueReference="29" description="Relaxed angle of the glove at PIP2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.6E-2" max="2.048E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="q_relaxed[9]" valueReference="30" description="Relaxed angle of the glove at DIP2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.97E-1" max="1.366E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="q_relaxed[10]" valueReference="31" description="Relaxed angle of the glove at MCP3.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.97E-1" max="1.52E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="q_relaxed[11]" valueReference="32" description="Relaxed angle of the glove at MCP3.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.99E-1" max="1.483E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="q_relaxed[12]" valueReference="33" description="Relaxed angle of the glove at PIP3, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.26E-1" max="2.017E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="q_relaxed[13]" valueReference="34" description="Relaxed angle of the glove at DIP3, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.12E-1" max="1.515E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="q_relaxed[14]" valueReference="35" description="Relaxed angle of the glove at MCP4.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-4.07E-1" max="2.5E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="q_relaxed[15]" valueReference="36" description="Relaxed angle of the glove at MCP4.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.87E-1" max="1.536E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="q_relaxed[16]" valueReference="37" description="Relaxed angle of the glove at PIP4, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.79E-1" max="1.98E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="q_relaxed[17]" valueReference="38" description="Relaxed angle of the glove at DIP4, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.47E-1" max="1.281E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="q_relaxed[18]" valueReference="39" description="Relaxed angle of the glove at IMC45, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0.0" max="5.03E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="q_relaxed[19]" valueReference="40" description="Relaxed angle of the glove at MCP5.1, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.14E-1" max="1.06E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="q_relaxed[20]" valueReference="41" description="Relaxed angle of the glove at MCP5.2, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-9.08E-1" max="1.659E0" start="2.443E-1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="q_relaxed[21]" valueReference="42" description="Relaxed angle of the glove at PIP5, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.79E-1" max="1.796E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="q_relaxed[22]" valueReference="43" description="Relaxed angle of the glove at DIP5, within its range of motion (Table IV)" causality="parameter" variability="tunable">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.31E-1" max="1.376E0" start="3.491E-1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q_lower[1]" valueReference="44" description="Lower range-of-motion limit of CMC1.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="q_lower[2]" valueReference="45" description="Lower range-of-motion limit of CMC1.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-7.62E-1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q_lower[3]" valueReference="46" description="Lower range-of-motion limit of MCP1.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-4.84E-1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="q_lower[4]" valueReference="47" description="Lower range-of-motion limit of MCP1.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-8.05E-1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q_lower[5]" valueReference="48" description="Lower range-of-motion limit of IP1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-4.82E-1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="q_lower[6]" valueReference="49" description="Lower range-of-motion limit of MCP2.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-8.09E-1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="q_lower[7]" valueReference="50" description="Lower range-of-motion limit of MCP2.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.56E-1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="q_lower[8]" valueReference="51" description="Lower range-of-motion limit of PIP2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.6E-2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="q_lower[9]" valueReference="52" description="Lower range-of-motion limit of DIP2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.97E-1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="q_lower[10]" valueReference="53" description="Lower range-of-motion limit of MCP3.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.97E-1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="q_lower[11]" valueReference="54" description="Lower range-of-motion limit of MCP3.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.99E-1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="q_lower[12]" valueReference="55" description="Lower range-of-motion limit of PIP3 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.26E-1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q_lower[13]" valueReference="56" description="Lower range-of-motion limit of DIP3 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-4.12E-1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="q_lower[14]" valueReference="57" description="Lower range-of-motion limit of MCP4.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-4.07E-1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q_lower[15]" valueReference="58" description="Lower range-of-motion limit of MCP4.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.87E-1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="q_lower[16]" valueReference="59" description="Lower range-of-motion limit of PIP4 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.79E-1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="q_lower[17]" valueReference="60" description="Lower range-of-motion limit of DIP4 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.47E-1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="q_lower[18]" valueReference="61" description="Lower range-of-motion limit of IMC45 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="q_lower[19]" valueReference="62" description="Lower range-of-motion limit of MCP5.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-7.14E-1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="q_lower[20]" valueReference="63" description="Lower range-of-motion limit of MCP5.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-9.08E-1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="q_lower[21]" valueReference="64" description="Lower range-of-motion limit of PIP5 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.79E-1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="q_lower[22]" valueReference="65" description="Lower range-of-motion limit of DIP5 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.31E-1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="q_upper[1]" valueReference="66" description="Upper range-of-motion limit of CMC1.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.285E0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="q_upper[2]" valueReference="67" description="Upper range-of-motion limit of CMC1.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.63E-1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="q_upper[3]" valueReference="68" description="Upper range-of-motion limit of MCP1.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.36E-1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="q_upper[4]" valueReference="69" description="Upper range-of-motion limit of MCP1.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="8.29E-1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="q_upper[5]" valueReference="70" description="Upper range-of-motion limit of IP1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.317E0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="q_upper[6]" valueReference="71" description="Upper range-of-motion limit of MCP2.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.32E-1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="q_upper[7]" valueReference="72" description="Upper range-of-motion limit of MCP2.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.152E0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="q_upper[8]" valueReference="73" description="Upper range-of-motion limit of PIP2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.048E0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="q_upper[9]" valueReference="74" description="Upper range-of-motion limit of DIP2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.366E0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="q_upper[10]" valueReference="75" description="Upper range-of-motion limit of MCP3.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.52E-1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="q_upper[11]" valueReference="76" description="Upper range-of-motion limit of MCP3.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.483E0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="q_upper[12]" valueReference="77" description="Upper range-of-motion limit of PIP3 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.017E0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="q_upper[13]" valueReference="78" description="Upper range-of-motion limit of DIP3 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.515E0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="q_upper[14]" valueReference="79" description="Upper range-of-motion limit of MCP4.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.5E-1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="q_upper[15]" valueReference="80" description="Upper range-of-motion limit of MCP4.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.536E0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="q_upper[16]" valueReference="81" description="Upper range-of-motion limit of PIP4 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.98E0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="q_upper[17]" valueReference="82" description="Upper range-of-motion limit of DIP4 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.281E0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="q_upper[18]" valueReference="83" description="Upper range-of-motion limit of IMC45 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="5.03E-1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="q_upper[19]" valueReference="84" description="Upper range-of-motion limit of MCP5.1 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.06E-1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="q_upper[20]" valueReference="85" description="Upper range-of-motion limit of MCP5.2 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.659E0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="q_upper[21]" valueReference="86" description="Upper range-of-motion limit of PIP5 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.796E0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="q_upper[22]" valueReference="87" description="Upper range-of-motion limit of DIP5 (wall; Table IV)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.376E0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="glove_stiffness[1]" valueReference="88" description="EVA glove stiffness K at CMC1.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="glove_stiffness[2]" valueReference="89" description="EVA glove stiffness K at CMC1.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="glove_stiffness[3]" valueReference="90" description="EVA glove stiffness K at MCP1.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="glove_stiffness[4]" valueReference="91" description="EVA glove stiffness K at MCP1.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="5.2E0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="glove_stiffness[5]" valueReference="92" description="EVA glove stiffness K at IP1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="3.2E0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="glove_stiffness[6]" valueReference="93" description="EVA glove stiffness K at MCP2.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="glove_stiffness[7]" valueReference="94" description="EVA glove stiffness K at MCP2.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="5.2E0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="glove_stiffness[8]" valueReference="95" description="EVA glove stiffness K at PIP2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="3.2E0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="glove_stiffness[9]" valueReference="96" description="EVA glove stiffness K at DIP2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="2.8E0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="glove_stiffness[10]" valueReference="97" description="EVA glove stiffness K at MCP3.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="glove_stiffness[11]" valueReference="98" description="EVA glove stiffness K at MCP3.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="5.2E0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="glove_stiffness[12]" valueReference="99" description="EVA glove stiffness K at PIP3 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="3.2E0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="glove_stiffness[13]" valueReference="100" description="EVA glove stiffness K at DIP3 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="2.8E0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="glove_stiffness[14]" valueReference="101" description="EVA glove stiffness K at MCP4.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="glove_stiffness[15]" valueReference="102" description="EVA glove stiffness K at MCP4.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="5.2E0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="glove_stiffness[16]" valueReference="103" description="EVA glove stiffness K at PIP4 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="3.2E0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="glove_stiffness[17]" valueReference="104" description="EVA glove stiffness K at DIP4 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="2.8E0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="glove_stiffness[18]" valueReference="105" description="EVA glove stiffness K at IMC45 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="glove_stiffness[19]" valueReference="106" description="EVA glove stiffness K at MCP5.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="6.4E0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="glove_stiffness[20]" valueReference="107" description="EVA glove stiffness K at MCP5.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="5.2E0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="glove_stiffness[21]" valueReference="108" description="EVA glove stiffness K at PIP5 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="3.2E0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="glove_stiffness[22]" valueReference="109" description="EVA glove stiffness K at DIP5 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="1000.0" start="2.8E0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="glove_damping[1]" valueReference="110" description="EVA glove damping D at CMC1.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="glove_damping[2]" valueReference="111" description="EVA glove damping D at CMC1.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="glove_damping[3]" valueReference="112" description="EVA glove damping D at MCP1.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="glove_damping[4]" valueReference="113" description="EVA glove damping D at MCP1.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="glove_damping[5]" valueReference="114" description="EVA glove damping D at IP1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="glove_damping[6]" valueReference="115" description="EVA glove damping D at MCP2.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="glove_damping[7]" valueReference="116" description="EVA glove damping D at MCP2.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="glove_damping[8]" valueReference="117" description="EVA glove damping D at PIP2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="glove_damping[9]" valueReference="118" description="EVA glove damping D at DIP2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="glove_damping[10]" valueReference="119" description="EVA glove damping D at MCP3.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="glove_damping[11]" valueReference="120" description="EVA glove damping D at MCP3.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="glove_damping[12]" valueReference="121" description="EVA glove damping D at PIP3 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="glove_damping[13]" valueReference="122" description="EVA glove damping D at DIP3 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="glove_damping[14]" valueReference="123" description="EVA glove damping D at MCP4.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="glove_damping[15]" valueReference="124" description="EVA glove damping D at MCP4.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="glove_damping[16]" valueReference="125" description="EVA glove damping D at PIP4 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="glove_damping[17]" valueReference="126" description="EVA glove damping D at DIP4 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="glove_damping[18]" valueReference="127" description="EVA glove damping D at IMC45 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="glove_damping[19]" valueReference="128" description="EVA glove damping D at MCP5.1 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="glove_damping[20]" valueReference="129" description="EVA glove damping D at MCP5.2 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="glove_damping[21]" valueReference="130" description="EVA glove damping D at PIP5 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="glove_damping[22]" valueReference="131" description="EVA glove damping D at DIP5 (Table V)" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="1E-3" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="pressure_coefficient[1]" valueReference="132" description="Opening torque per pascal of suit pressure at CMC1.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="pressure_coefficient[2]" valueReference="133" description="Opening torque per pascal of suit pressure at CMC1.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="pressure_coefficient[3]" valueReference="134" description="Opening torque per pascal of suit pressure at MCP1.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="pressure_coefficient[4]" valueReference="135" description="Opening torque per pascal of suit pressure at MCP1.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="6E-6"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="pressure_coefficient[5]" valueReference="136" description="Opening torque per pascal of suit pressure at IP1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="pressure_coefficient[6]" valueReference="137" description="Opening torque per pascal of suit pressure at MCP2.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="pressure_coefficient[7]" valueReference="138" description="Opening torque per pascal of suit pressure at MCP2.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="1E-5"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="pressure_coefficient[8]" valueReference="139" description="Opening torque per pascal of suit pressure at PIP2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="7E-6"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="pressure_coefficient[9]" valueReference="140" description="Opening torque per pascal of suit pressure at DIP2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="pressure_coefficient[10]" valueReference="141" description="Opening torque per pascal of suit pressure at MCP3.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="pressure_coefficient[11]" valueReference="142" description="Opening torque per pascal of suit pressure at MCP3.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="1E-5"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="pressure_coefficient[12]" valueReference="143" description="Opening torque per pascal of suit pressure at PIP3 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="7E-6"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="pressure_coefficient[13]" valueReference="144" description="Opening torque per pascal of suit pressure at DIP3 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="pressure_coefficient[14]" valueReference="145" description="Opening torque per pascal of suit pressure at MCP4.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="pressure_coefficient[15]" valueReference="146" description="Opening torque per pascal of suit pressure at MCP4.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="1E-5"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="pressure_coefficient[16]" valueReference="147" description="Opening torque per pascal of suit pressure at PIP4 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="7E-6"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="pressure_coefficient[17]" valueReference="148" description="Opening torque per pascal of suit pressure at DIP4 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="pressure_coefficient[18]" valueReference="149" description="Opening torque per pascal of suit pressure at IMC45 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="pressure_coefficient[19]" valueReference="150" description="Opening torque per pascal of suit pressure at MCP5.1 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="0.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="pressure_coefficient[20]" valueReference="151" description="Opening torque per pascal of suit pressure at MCP5.2 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="1E-5"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="pressure_coefficient[21]" valueReference="152" description="Opening torque per pascal of suit pressure at PIP5 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="7E-6"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="pressure_coefficient[22]" valueReference="153" description="Opening torque per pascal of suit pressure at DIP5 (dV/dq of the glove; placeholder)" causality="parameter" variability="tunable">
      <Real unit="N.m/Pa" min="0.0" max="1E-3" start="4E-6"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="suit_pressure" valueReference="154" description="Suit pressure (29.6 kPa for the EVA suit)" causality="parameter" variability="tunable">
      <Real declaredType="Pressure" unit="Pa" displayUnit="kPa" min="0.0" max="100000.0" start="29600.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="limits_enabled" valueReference="0" description="Joint-limit walls (Table IV ranges) active" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wall_stiffness" valueReference="155" description="Stiffness of the one-sided joint-limit walls (placeholder)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1.0" max="10000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="max_step" valueReference="156" description="Largest internal step: a communication step is split into equal RK4 steps of at most this" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-6" max="1E-2" start="1E-3"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="hand_length" valueReference="157" description="Hand length, wrist crease to the middle fingertip: scales every length.* geometry.metacarpal_base, tendon.anchor and tendon.bearing_distance.* (given for 0.193 m, the 50th-percentile man of ANSUR II)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1.4E-1" max="2.4E-1" start="1.93E-1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="length.MC1" valueReference="158" description="Length of segment MC1, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.844E-2"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="length.PP1" valueReference="159" description="Length of segment PP1, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="3.748E-2"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="length.PD1" valueReference="160" description="Length of segment PD1, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="3.049E-2"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="length.MC2" valueReference="161" description="Length of segment MC2, joint centre to joint centre (tip), for a 0.193 m hand (palm placement, see README)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.7E-2"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="length.PP2" valueReference="162" description="Length of segment PP2, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.658E-2"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="length.PM2" valueReference="163" description="Length of segment PM2, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="2.794E-2"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="length.PD2" valueReference="164" description="Length of segment PD2, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="1.872E-2"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="length.MC3" valueReference="165" description="Length of segment MC3, joint centre to joint centre (tip), for a 0.193 m hand (palm placement, see README)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.88E-2"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="length.PP3" valueReference="166" description="Length of segment PP3, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="5.147E-2"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="length.PM3" valueReference="167" description="Length of segment PM3, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="3.304E-2"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="length.PD3" valueReference="168" description="Length of segment PD3, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="2.084E-2"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="length.MC4" valueReference="169" description="Length of segment MC4, joint centre to joint centre (tip), for a 0.193 m hand (palm placement, see README)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="5.08E-2"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="length.PP4" valueReference="170" description="Length of segment PP4, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.767E-2"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="length.PM4" valueReference="171" description="Length of segment PM4, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="3.186E-2"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="length.PD4" valueReference="172" description="Length of segment PD4, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="2.065E-2"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="length.MC5" valueReference="173" description="Length of segment MC5, joint centre to joint centre (tip), for a 0.193 m hand (palm placement, see README)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="4.53E-2"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="length.PP5" valueReference="174" description="Length of segment PP5, joint centre to joint centre (tip), for a 0.193 m hand (Table III)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="3.901E-2"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="length.PM5" valueReference="175" description="Length of segment PM5, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="2.258E-2"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="length.PD5" valueReference="176" description="Length of segment PD5, joint centre to joint centre (tip), for a 0.193 m hand (Buchholz et al. 1992 proportion)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="2E-1" start="1.795E-2"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="geometry.metacarpal_base[1,1]" valueReference="177" description="x of the thumb metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="1E-2"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="geometry.metacarpal_base[1,2]" valueReference="178" description="y of the thumb metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="2.2E-2"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="geometry.metacarpal_base[1,3]" valueReference="179" description="z of the thumb metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-1E-2"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="geometry.metacarpal_base[2,1]" valueReference="180" description="x of the index metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="4E-2"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="geometry.metacarpal_base[2,2]" valueReference="181" description="y of the index metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="1.6E-2"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="geometry.metacarpal_base[2,3]" valueReference="182" description="z of the index metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="geometry.metacarpal_base[3,1]" valueReference="183" description="x of the middle metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="4E-2"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="geometry.metacarpal_base[3,2]" valueReference="184" description="y of the middle metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="4E-3"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="geometry.metacarpal_base[3,3]" valueReference="185" description="z of the middle metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="geometry.metacarpal_base[4,1]" valueReference="186" description="x of the ring metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="3.2E-2"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="geometry.metacarpal_base[4,2]" valueReference="187" description="y of the ring metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-8E-3"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="geometry.metacarpal_base[4,3]" valueReference="188" description="z of the ring metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="geometry.metacarpal_base[5,1]" valueReference="189" description="x of the little metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="3E-2"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="geometry.metacarpal_base[5,2]" valueReference="190" description="y of the little metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-1.8E-2"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="geometry.metacarpal_base[5,3]" valueReference="191" description="z of the little metacarpal&apos;s base in the palm frame (thumb: CMC1), 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="geometry.metacarpal_angle[1]" valueReference="192" description="Direction of the thumb metacarpal in the palm plane, from +x toward +y" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="8E-1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="geometry.metacarpal_angle[2]" valueReference="193" description="Direction of the index metacarpal in the palm plane, from +x toward +y" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="geometry.metacarpal_angle[3]" valueReference="194" description="Direction of the middle metacarpal in the palm plane, from +x toward +y" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="geometry.metacarpal_angle[4]" valueReference="195" description="Direction of the ring metacarpal in the palm plane, from +x toward +y" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1E-1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="geometry.metacarpal_angle[5]" valueReference="196" description="Direction of the little metacarpal in the palm plane, from +x toward +y" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2E-1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="tendon.bearing_height" valueReference="197" description="Distance of the roller bearings from the bone axis, flexion side (not scaled)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="5E-2" start="1.2E-2"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="tendon.bearing_distance.MC1" valueReference="198" description="Distance of the bearing on MC1 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of MC1)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.8E-2"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="tendon.bearing_distance.PP1" valueReference="199" description="Distance of the bearing on PP1 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PP1)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.3E-2"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="tendon.bearing_distance.PP2" valueReference="200" description="Distance of the bearing on PP2 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PP2)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.65E-2"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="tendon.bearing_distance.PM2" valueReference="201" description="Distance of the bearing on PM2 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PM2)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.37E-2"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="tendon.bearing_distance.PP3" valueReference="202" description="Distance of the bearing on PP3 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PP3)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.8E-2"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="tendon.bearing_distance.PM3" valueReference="203" description="Distance of the bearing on PM3 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PM3)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.78E-2"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="tendon.bearing_distance.PP4" valueReference="204" description="Distance of the bearing on PP4 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PP4)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.76E-2"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="tendon.bearing_distance.PM4" valueReference="205" description="Distance of the bearing on PM4 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PM4)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.56E-2"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="tendon.bearing_distance.PP5" valueReference="206" description="Distance of the bearing on PP5 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PP5)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="2.51E-2"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="tendon.bearing_distance.PM5" valueReference="207" description="Distance of the bearing on PM5 from its proximal joint, along the bone, for a 0.193 m hand (Table IV&apos;s length of PM5)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="2E-1" start="1.92E-2"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="tendon.metacarpal_fraction" valueReference="208" description="Position of the long fingers&apos; palm bearings along their metacarpal (fraction)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="8E-1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="tendon.tip_height" valueReference="209" description="Distance of the tendon&apos;s end from the distal phalanx&apos;s axis" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="5E-2" start="8E-3"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="tendon.anchor[1,1]" valueReference="210" description="x of the thumb tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="tendon.anchor[1,2]" valueReference="211" description="y of the thumb tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="tendon.anchor[1,3]" valueReference="212" description="z of the thumb tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-2E-2"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="tendon.anchor[2,1]" valueReference="213" description="x of the index tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="tendon.anchor[2,2]" valueReference="214" description="y of the index tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="1E-2"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="tendon.anchor[2,3]" valueReference="215" description="z of the index tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-2E-2"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="tendon.anchor[3,1]" valueReference="216" description="x of the middle tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="tendon.anchor[3,2]" valueReference="217" description="y of the middle tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="3E-3"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="tendon.anchor[3,3]" valueReference="218" description="z of the middle tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-2E-2"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="tendon.anchor[4,1]" valueReference="219" description="x of the ring tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="tendon.anchor[4,2]" valueReference="220" description="y of the ring tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-6E-3"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="tendon.anchor[4,3]" valueReference="221" description="z of the ring tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-2E-2"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="tendon.anchor[5,1]" valueReference="222" description="x of the little tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="tendon.anchor[5,2]" valueReference="223" description="y of the little tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-1.4E-2"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="tendon.anchor[5,3]" valueReference="224" description="z of the little tendon&apos;s anchor on the palm, palm frame, 0.193 m hand" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2E-1" max="2E-1" start="-2E-2"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="tendon.heating_time" valueReference="225" description="SMA actuator time constant while the force rises (heating)" causality="parameter" variability="tunable">
      <Real declaredType="Time" unit="s" min="1E-3" max="100.0" start="3E-1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="tendon.cooling_time" valueReference="226" description="SMA actuator time constant while the force falls (cooling)" causality="parameter" variability="tunable">
      <Real declaredType="Time" unit="s" min="1E-3" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="tendon.max_force" valueReference="227" description="Largest tendon force the actuator delivers" causality="parameter" variability="tunable">
      <Real declaredType="Force" unit="N" min="0.0" max="2000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="tau_human[1]" valueReference="228" description="Torque the astronaut applies at CMC1.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="tau_human[2]" valueReference="229" description="Torque the astronaut applies at CMC1.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="tau_human[3]" valueReference="230" description="Torque the astronaut applies at MCP1.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="tau_human[4]" valueReference="231" description="Torque the astronaut applies at MCP1.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="tau_human[5]" valueReference="232" description="Torque the astronaut applies at IP1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="tau_human[6]" valueReference="233" description="Torque the astronaut applies at MCP2.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="tau_human[7]" valueReference="234" description="Torque the astronaut applies at MCP2.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="tau_human[8]" valueReference="235" description="Torque the astronaut applies at PIP2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="tau_human[9]" valueReference="236" description="Torque the astronaut applies at DIP2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="tau_human[10]" valueReference="237" description="Torque the astronaut applies at MCP3.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="tau_human[11]" valueReference="238" description="Torque the astronaut applies at MCP3.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="tau_human[12]" valueReference="239" description="Torque the astronaut applies at PIP3" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="tau_human[13]" valueReference="240" description="Torque the astronaut applies at DIP3" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="tau_human[14]" valueReference="241" description="Torque the astronaut applies at MCP4.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="tau_human[15]" valueReference="242" description="Torque the astronaut applies at MCP4.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="tau_human[16]" valueReference="243" description="Torque the astronaut applies at PIP4" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="tau_human[17]" valueReference="244" description="Torque the astronaut applies at DIP4" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="tau_human[18]" valueReference="245" description="Torque the astronaut applies at IMC45" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="tau_human[19]" valueReference="246" description="Torque the astronaut applies at MCP5.1" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="tau_human[20]" valueReference="247" description="Torque the astronaut applies at MCP5.2" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="tau_human[21]" valueReference="248" description="Torque the astronaut applies at PIP5" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="tau_human[22]" valueReference="249" description="Torque the astronaut applies at DIP5" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="tip_force[1]" valueReference="250" description="Force the astronaut presses on the thumb fingertip sensor" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="tip_force[2]" valueReference="251" description="Force the astronaut presses on the index fingertip sensor" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="tip_force[3]" valueReference="252" description="Force the astronaut presses on the middle fingertip sensor" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="tip_force[4]" valueReference="253" description="Force the astronaut presses on the ring fingertip sensor" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="tip_force[5]" valueReference="254" description="Force the astronaut presses on the little fingertip sensor" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="500.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="tendon_force_command[1]" valueReference="255" description="Tendon force command of the thumb SMA actuator (clamped to tendon.max_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="tendon_force_command[2]" valueReference="256" description="Tendon force command of the index SMA actuator (clamped to tendon.max_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="tendon_force_command[3]" valueReference="257" description="Tendon force command of the middle SMA actuator (clamped to tendon.max_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="tendon_force_command[4]" valueReference="258" description="Tendon force command of the ring SMA actuator (clamped to tendon.max_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="tendon_force_command[5]" valueReference="259" description="Tendon force command of the little SMA actuator (clamped to tendon.max_force)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="q[1]" valueReference="260" description="Angle of CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="q[2]" valueReference="261" description="Angle of CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="q[3]" valueReference="262" description="Angle of MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="q[4]" valueReference="263" description="Angle of MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="q[5]" valueReference="264" description="Angle of IP1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="q[6]" valueReference="265" description="Angle of MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="q[7]" valueReference="266" description="Angle of MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="q[8]" valueReference="267" description="Angle of PIP2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="q[9]" valueReference="268" description="Angle of DIP2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="q[10]" valueReference="269" description="Angle of MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="q[11]" valueReference="270" description="Angle of MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="q[12]" valueReference="271" description="Angle of PIP3" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="q[13]" valueReference="272" description="Angle of DIP3" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="q[14]" valueReference="273" description="Angle of MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="q[15]" valueReference="274" description="Angle of MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="q[16]" valueReference="275" description="Angle of PIP4" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="q[17]" valueReference="276" description="Angle of DIP4" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="q[18]" valueReference="277" description="Angle of IMC45" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="q[19]" valueReference="278" description="Angle of MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="q[20]" valueReference="279" description="Angle of MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="q[21]" valueReference="280" description="Angle of PIP5" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="q[22]" valueReference="281" description="Angle of DIP5" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="qd[1]" valueReference="282" description="Angular velocity of CMC1.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="qd[2]" valueReference="283" description="Angular velocity of CMC1.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="qd[3]" valueReference="284" description="Angular velocity of MCP1.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="qd[4]" valueReference="285" description="Angular velocity of MCP1.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="qd[5]" valueReference="286" description="Angular velocity of IP1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="qd[6]" valueReference="287" description="Angular velocity of MCP2.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="qd[7]" valueReference="288" description="Angular velocity of MCP2.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="qd[8]" valueReference="289" description="Angular velocity of PIP2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="qd[9]" valueReference="290" description="Angular velocity of DIP2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="qd[10]" valueReference="291" description="Angular velocity of MCP3.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="qd[11]" valueReference="292" description="Angular velocity of MCP3.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="qd[12]" valueReference="293" description="Angular velocity of PIP3" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="qd[13]" valueReference="294" description="Angular velocity of DIP3" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="qd[14]" valueReference="295" description="Angular velocity of MCP4.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="qd[15]" valueReference="296" description="Angular velocity of MCP4.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="qd[16]" valueReference="297" description="Angular velocity of PIP4" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="qd[17]" valueReference="298" description="Angular velocity of DIP4" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="qd[18]" valueReference="299" description="Angular velocity of IMC45" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="qd[19]" valueReference="300" description="Angular velocity of MCP5.1" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="qd[20]" valueReference="301" description="Angular velocity of MCP5.2" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="qd[21]" valueReference="302" description="Angular velocity of PIP5" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="qd[22]" valueReference="303" description="Angular velocity of DIP5" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="tau_human_total[1]" valueReference="304" description="astronaut torque: tau_human plus the tip-sensor push at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="tau_human_total[2]" valueReference="305" description="astronaut torque: tau_human plus the tip-sensor push at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="tau_human_total[3]" valueReference="306" description="astronaut torque: tau_human plus the tip-sensor push at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="tau_human_total[4]" valueReference="307" description="astronaut torque: tau_human plus the tip-sensor push at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="tau_human_total[5]" valueReference="308" description="astronaut torque: tau_human plus the tip-sensor push at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="tau_human_total[6]" valueReference="309" description="astronaut torque: tau_human plus the tip-sensor push at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="tau_human_total[7]" valueReference="310" description="astronaut torque: tau_human plus the tip-sensor push at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="tau_human_total[8]" valueReference="311" description="astronaut torque: tau_human plus the tip-sensor push at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="tau_human_total[9]" valueReference="312" description="astronaut torque: tau_human plus the tip-sensor push at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="tau_human_total[10]" valueReference="313" description="astronaut torque: tau_human plus the tip-sensor push at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="tau_human_total[11]" valueReference="314" description="astronaut torque: tau_human plus the tip-sensor push at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="tau_human_total[12]" valueReference="315" description="astronaut torque: tau_human plus the tip-sensor push at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="tau_human_total[13]" valueReference="316" description="astronaut torque: tau_human plus the tip-sensor push at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="tau_human_total[14]" valueReference="317" description="astronaut torque: tau_human plus the tip-sensor push at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="tau_human_total[15]" valueReference="318" description="astronaut torque: tau_human plus the tip-sensor push at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="tau_human_total[16]" valueReference="319" description="astronaut torque: tau_human plus the tip-sensor push at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="tau_human_total[17]" valueReference="320" description="astronaut torque: tau_human plus the tip-sensor push at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="tau_human_total[18]" valueReference="321" description="astronaut torque: tau_human plus the tip-sensor push at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="tau_human_total[19]" valueReference="322" description="astronaut torque: tau_human plus the tip-sensor push at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="tau_human_total[20]" valueReference="323" description="astronaut torque: tau_human plus the tip-sensor push at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="tau_human_total[21]" valueReference="324" description="astronaut torque: tau_human plus the tip-sensor push at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="tau_human_total[22]" valueReference="325" description="astronaut torque: tau_human plus the tip-sensor push at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="tau_tip[1]" valueReference="326" description="part of tau_human_total from the tip-sensor push at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="tau_tip[2]" valueReference="327" description="part of tau_human_total from the tip-sensor push at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="tau_tip[3]" valueReference="328" description="part of tau_human_total from the tip-sensor push at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="tau_tip[4]" valueReference="329" description="part of tau_human_total from the tip-sensor push at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="tau_tip[5]" valueReference="330" description="part of tau_human_total from the tip-sensor push at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="tau_tip[6]" valueReference="331" description="part of tau_human_total from the tip-sensor push at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="tau_tip[7]" valueReference="332" description="part of tau_human_total from the tip-sensor push at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="tau_tip[8]" valueReference="333" description="part of tau_human_total from the tip-sensor push at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="tau_tip[9]" valueReference="334" description="part of tau_human_total from the tip-sensor push at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="tau_tip[10]" valueReference="335" description="part of tau_human_total from the tip-sensor push at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="tau_tip[11]" valueReference="336" description="part of tau_human_total from the tip-sensor push at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="tau_tip[12]" valueReference="337" description="part of tau_human_total from the tip-sensor push at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="tau_tip[13]" valueReference="338" description="part of tau_human_total from the tip-sensor push at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="tau_tip[14]" valueReference="339" description="part of tau_human_total from the tip-sensor push at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="tau_tip[15]" valueReference="340" description="part of tau_human_total from the tip-sensor push at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="tau_tip[16]" valueReference="341" description="part of tau_human_total from the tip-sensor push at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="tau_tip[17]" valueReference="342" description="part of tau_human_total from the tip-sensor push at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="tau_tip[18]" valueReference="343" description="part of tau_human_total from the tip-sensor push at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="tau_tip[19]" valueReference="344" description="part of tau_human_total from the tip-sensor push at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="tau_tip[20]" valueReference="345" description="part of tau_human_total from the tip-sensor push at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="tau_tip[21]" valueReference="346" description="part of tau_human_total from the tip-sensor push at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="tau_tip[22]" valueReference="347" description="part of tau_human_total from the tip-sensor push at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="tau_device[1]" valueReference="348" description="HEMS tendon torque at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="tau_device[2]" valueReference="349" description="HEMS tendon torque at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="tau_device[3]" valueReference="350" description="HEMS tendon torque at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="tau_device[4]" valueReference="351" description="HEMS tendon torque at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="tau_device[5]" valueReference="352" description="HEMS tendon torque at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="tau_device[6]" valueReference="353" description="HEMS tendon torque at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="tau_device[7]" valueReference="354" description="HEMS tendon torque at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="tau_device[8]" valueReference="355" description="HEMS tendon torque at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="tau_device[9]" valueReference="356" description="HEMS tendon torque at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="tau_device[10]" valueReference="357" description="HEMS tendon torque at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="tau_device[11]" valueReference="358" description="HEMS tendon torque at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="tau_device[12]" valueReference="359" description="HEMS tendon torque at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="tau_device[13]" valueReference="360" description="HEMS tendon torque at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="tau_device[14]" valueReference="361" description="HEMS tendon torque at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="tau_device[15]" valueReference="362" description="HEMS tendon torque at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="tau_device[16]" valueReference="363" description="HEMS tendon torque at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="tau_device[17]" valueReference="364" description="HEMS tendon torque at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="tau_device[18]" valueReference="365" description="HEMS tendon torque at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="tau_device[19]" valueReference="366" description="HEMS tendon torque at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="tau_device[20]" valueReference="367" description="HEMS tendon torque at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="tau_device[21]" valueReference="368" description="HEMS tendon torque at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="tau_device[22]" valueReference="369" description="HEMS tendon torque at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="tau_glove[1]" valueReference="370" description="EVA glove torque -K (q - q_relaxed) - D qd at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="tau_glove[2]" valueReference="371" description="EVA glove torque -K (q - q_relaxed) - D qd at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="tau_glove[3]" valueReference="372" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="tau_glove[4]" valueReference="373" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="tau_glove[5]" valueReference="374" description="EVA glove torque -K (q - q_relaxed) - D qd at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="tau_glove[6]" valueReference="375" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="tau_glove[7]" valueReference="376" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="tau_glove[8]" valueReference="377" description="EVA glove torque -K (q - q_relaxed) - D qd at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="tau_glove[9]" valueReference="378" description="EVA glove torque -K (q - q_relaxed) - D qd at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="tau_glove[10]" valueReference="379" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="tau_glove[11]" valueReference="380" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="tau_glove[12]" valueReference="381" description="EVA glove torque -K (q - q_relaxed) - D qd at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="tau_glove[13]" valueReference="382" description="EVA glove torque -K (q - q_relaxed) - D qd at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="tau_glove[14]" valueReference="383" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="tau_glove[15]" valueReference="384" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="tau_glove[16]" valueReference="385" description="EVA glove torque -K (q - q_relaxed) - D qd at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="tau_glove[17]" valueReference="386" description="EVA glove torque -K (q - q_relaxed) - D qd at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="tau_glove[18]" valueReference="387" description="EVA glove torque -K (q - q_relaxed) - D qd at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="tau_glove[19]" valueReference="388" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="tau_glove[20]" valueReference="389" description="EVA glove torque -K (q - q_relaxed) - D qd at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="tau_glove[21]" valueReference="390" description="EVA glove torque -K (q - q_relaxed) - D qd at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="tau_glove[22]" valueReference="391" description="EVA glove torque -K (q - q_relaxed) - D qd at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="tau_pressure[1]" valueReference="392" description="suit pressure torque at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="tau_pressure[2]" valueReference="393" description="suit pressure torque at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="tau_pressure[3]" valueReference="394" description="suit pressure torque at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="tau_pressure[4]" valueReference="395" description="suit pressure torque at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="tau_pressure[5]" valueReference="396" description="suit pressure torque at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="tau_pressure[6]" valueReference="397" description="suit pressure torque at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="tau_pressure[7]" valueReference="398" description="suit pressure torque at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="tau_pressure[8]" valueReference="399" description="suit pressure torque at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="tau_pressure[9]" valueReference="400" description="suit pressure torque at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="tau_pressure[10]" valueReference="401" description="suit pressure torque at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="tau_pressure[11]" valueReference="402" description="suit pressure torque at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="tau_pressure[12]" valueReference="403" description="suit pressure torque at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="tau_pressure[13]" valueReference="404" description="suit pressure torque at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="tau_pressure[14]" valueReference="405" description="suit pressure torque at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="tau_pressure[15]" valueReference="406" description="suit pressure torque at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="tau_pressure[16]" valueReference="407" description="suit pressure torque at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="tau_pressure[17]" valueReference="408" description="suit pressure torque at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="tau_pressure[18]" valueReference="409" description="suit pressure torque at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="tau_pressure[19]" valueReference="410" description="suit pressure torque at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="tau_pressure[20]" valueReference="411" description="suit pressure torque at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="tau_pressure[21]" valueReference="412" description="suit pressure torque at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="tau_pressure[22]" valueReference="413" description="suit pressure torque at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="tau_wall[1]" valueReference="414" description="joint-limit wall torque at CMC1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="tau_wall[2]" valueReference="415" description="joint-limit wall torque at CMC1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="tau_wall[3]" valueReference="416" description="joint-limit wall torque at MCP1.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="tau_wall[4]" valueReference="417" description="joint-limit wall torque at MCP1.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="tau_wall[5]" valueReference="418" description="joint-limit wall torque at IP1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="tau_wall[6]" valueReference="419" description="joint-limit wall torque at MCP2.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="tau_wall[7]" valueReference="420" description="joint-limit wall torque at MCP2.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="tau_wall[8]" valueReference="421" description="joint-limit wall torque at PIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="tau_wall[9]" valueReference="422" description="joint-limit wall torque at DIP2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="tau_wall[10]" valueReference="423" description="joint-limit wall torque at MCP3.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="tau_wall[11]" valueReference="424" description="joint-limit wall torque at MCP3.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="tau_wall[12]" valueReference="425" description="joint-limit wall torque at PIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="tau_wall[13]" valueReference="426" description="joint-limit wall torque at DIP3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="tau_wall[14]" valueReference="427" description="joint-limit wall torque at MCP4.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="tau_wall[15]" valueReference="428" description="joint-limit wall torque at MCP4.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="tau_wall[16]" valueReference="429" description="joint-limit wall torque at PIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="tau_wall[17]" valueReference="430" description="joint-limit wall torque at DIP4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="tau_wall[18]" valueReference="431" description="joint-limit wall torque at IMC45" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="tau_wall[19]" valueReference="432" description="joint-limit wall torque at MCP5.1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="tau_wall[20]" valueReference="433" description="joint-limit wall torque at MCP5.2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="tau_wall[21]" valueReference="434" description="joint-limit wall torque at PIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="tau_wall[22]" valueReference="435" description="joint-limit wall torque at DIP5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="torque_residual" valueReference="436" description="max over joints of |tau_human_total + tau_device + tau_glove + tau_pressure + tau_wall|" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="tendon_force[1]" valueReference="437" description="Actual thumb tendon force (after the SMA actuator)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="tendon_force[2]" valueReference="438" description="Actual index tendon force (after the SMA actuator)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="tendon_force[3]" valueReference="439" description="Actual middle tendon force (after the SMA actuator)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="tendon_force[4]" valueReference="440" description="Actual ring tendon force (after the SMA actuator)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="tendon_force[5]" valueReference="441" description="Actual little tendon force (after the SMA actuator)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="tendon_length[1]" valueReference="442" description="Length of the thumb tendon from its anchor to the tip" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="tendon_length[2]" valueReference="443" description="Length of the index tendon from its anchor to the tip" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="tendon_length[3]" valueReference="444" description="Length of the middle tendon from its anchor to the tip" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="tendon_length[4]" valueReference="445" description="Length of the ring tendon from its anchor to the tip" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="tendon_length[5]" valueReference="446" description="Length of the little tendon from its anchor to the tip" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="tip_sensor_force[1]" valueReference="447" description="Reading of the thumb fingertip force sensor (tip_force sampled at the step)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="tip_sensor_force[2]" valueReference="448" description="Reading of the index fingertip force sensor (tip_force sampled at the step)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="tip_sensor_force[3]" valueReference="449" description="Reading of the middle fingertip force sensor (tip_force sampled at the step)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="tip_sensor_force[4]" valueReference="450" description="Reading of the ring fingertip force sensor (tip_force sampled at the step)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="tip_sensor_force[5]" valueReference="451" description="Reading of the little fingertip force sensor (tip_force sampled at the step)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="tip_position[1,1]" valueReference="452" description="x of the thumb fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="tip_position[1,2]" valueReference="453" description="y of the thumb fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="tip_position[1,3]" valueReference="454" description="z of the thumb fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="tip_position[2,1]" valueReference="455" description="x of the index fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="tip_position[2,2]" valueReference="456" description="y of the index fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="tip_position[2,3]" valueReference="457" description="z of the index fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="tip_position[3,1]" valueReference="458" description="x of the middle fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="tip_position[3,2]" valueReference="459" description="y of the middle fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="tip_position[3,3]" valueReference="460" description="z of the middle fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="tip_position[4,1]" valueReference="461" description="x of the ring fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="tip_position[4,2]" valueReference="462" description="y of the ring fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="tip_position[4,3]" valueReference="463" description="z of the ring fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="tip_position[5,1]" valueReference="464" description="x of the little fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="tip_position[5,2]" valueReference="465" description="y of the little fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="tip_position[5,3]" valueReference="466" description="z of the little fingertip, palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="attack_point[1,1]" valueReference="467" description="x of tendon attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="attack_point[1,2]" valueReference="468" description="y of tendon attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="attack_point[1,3]" valueReference="469" description="z of tendon attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="attack_point[2,1]" valueReference="470" description="x of tendon attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="attack_point[2,2]" valueReference="471" description="y of tendon attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="attack_point[2,3]" valueReference="472" description="z of tendon attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="attack_point[3,1]" valueReference="473" description="x of tendon attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="attack_point[3,2]" valueReference="474" description="y of tendon attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="attack_point[3,3]" valueReference="475" description="z of tendon attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="attack_point[4,1]" valueReference="476" description="x of tendon attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="attack_point[4,2]" valueReference="477" description="y of tendon attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="attack_point[4,3]" valueReference="478" description="z of tendon attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="attack_point[5,1]" valueReference="479" description="x of tendon attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="attack_point[5,2]" valueReference="480" description="y of tendon attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="attack_point[5,3]" valueReference="481" description="z of tendon attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="attack_point[6,1]" valueReference="482" description="x of tendon attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="attack_point[6,2]" valueReference="483" description="y of tendon attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="attack_point[6,3]" valueReference="484" description="z of tendon attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="attack_point[7,1]" valueReference="485" description="x of tendon attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="attack_point[7,2]" valueReference="486" description="y of tendon attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="attack_point[7,3]" valueReference="487" description="z of tendon attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="attack_point[8,1]" valueReference="488" description="x of tendon attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="attack_point[8,2]" valueReference="489" description="y of tendon attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="attack_point[8,3]" valueReference="490" description="z of tendon attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="attack_point[9,1]" valueReference="491" description="x of tendon attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="attack_point[9,2]" valueReference="492" description="y of tendon attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="attack_point[9,3]" valueReference="493" description="z of tendon attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="attack_point[10,1]" valueReference="494" description="x of tendon attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="attack_point[10,2]" valueReference="495" description="y of tendon attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="attack_point[10,3]" valueReference="496" description="z of tendon attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="attack_point[11,1]" valueReference="497" description="x of tendon attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="attack_point[11,2]" valueReference="498" description="y of tendon attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="attack_point[11,3]" valueReference="499" description="z of tendon attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="attack_point[12,1]" valueReference="500" description="x of tendon attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="attack_point[12,2]" valueReference="501" description="y of tendon attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="attack_point[12,3]" valueReference="502" description="z of tendon attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="attack_point[13,1]" valueReference="503" description="x of tendon attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="attack_point[13,2]" valueReference="504" description="y of tendon attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="attack_point[13,3]" valueReference="505" description="z of tendon attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="attack_point[14,1]" valueReference="506" description="x of tendon attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="attack_point[14,2]" valueReference="507" description="y of tendon attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="attack_point[14,3]" valueReference="508" description="z of tendon attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="attack_point[15,1]" valueReference="509" description="x of tendon attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="attack_point[15,2]" valueReference="510" description="y of tendon attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="attack_point[15,3]" valueReference="511" description="z of tendon attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="attack_point[16,1]" valueReference="512" description="x of tendon attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="attack_point[16,2]" valueReference="513" description="y of tendon attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="attack_point[16,3]" valueReference="514" description="z of tendon attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="attack_point[17,1]" valueReference="515" description="x of tendon attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="attack_point[17,2]" valueReference="516" description="y of tendon attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="attack_point[17,3]" valueReference="517" description="z of tendon attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="attack_point[18,1]" valueReference="518" description="x of tendon attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="attack_point[18,2]" valueReference="519" description="y of tendon attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="attack_point[18,3]" valueReference="520" description="z of tendon attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="attack_point[19,1]" valueReference="521" description="x of tendon attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="attack_point[19,2]" valueReference="522" description="y of tendon attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="attack_point[19,3]" valueReference="523" description="z of tendon attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="attack_force[1,1]" valueReference="524" description="x of the tendon force at attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="attack_force[1,2]" valueReference="525" description="y of the tendon force at attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="attack_force[1,3]" valueReference="526" description="z of the tendon force at attack point 1 (thumb MC1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="attack_force[2,1]" valueReference="527" description="x of the tendon force at attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="attack_force[2,2]" valueReference="528" description="y of the tendon force at attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="attack_force[2,3]" valueReference="529" description="z of the tendon force at attack point 2 (thumb PP1 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="attack_force[3,1]" valueReference="530" description="x of the tendon force at attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="attack_force[3,2]" valueReference="531" description="y of the tendon force at attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="attack_force[3,3]" valueReference="532" description="z of the tendon force at attack point 3 (thumb tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="attack_force[4,1]" valueReference="533" description="x of the tendon force at attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="attack_force[4,2]" valueReference="534" description="y of the tendon force at attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="attack_force[4,3]" valueReference="535" description="z of the tendon force at attack point 4 (index palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="attack_force[5,1]" valueReference="536" description="x of the tendon force at attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="attack_force[5,2]" valueReference="537" description="y of the tendon force at attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="attack_force[5,3]" valueReference="538" description="z of the tendon force at attack point 5 (index PP2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="attack_force[6,1]" valueReference="539" description="x of the tendon force at attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="attack_force[6,2]" valueReference="540" description="y of the tendon force at attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="attack_force[6,3]" valueReference="541" description="z of the tendon force at attack point 6 (index PM2 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="attack_force[7,1]" valueReference="542" description="x of the tendon force at attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="attack_force[7,2]" valueReference="543" description="y of the tendon force at attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="attack_force[7,3]" valueReference="544" description="z of the tendon force at attack point 7 (index tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="attack_force[8,1]" valueReference="545" description="x of the tendon force at attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="attack_force[8,2]" valueReference="546" description="y of the tendon force at attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="attack_force[8,3]" valueReference="547" description="z of the tendon force at attack point 8 (middle palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="attack_force[9,1]" valueReference="548" description="x of the tendon force at attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="attack_force[9,2]" valueReference="549" description="y of the tendon force at attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="attack_force[9,3]" valueReference="550" description="z of the tendon force at attack point 9 (middle PP3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="attack_force[10,1]" valueReference="551" description="x of the tendon force at attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="attack_force[10,2]" valueReference="552" description="y of the tendon force at attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="attack_force[10,3]" valueReference="553" description="z of the tendon force at attack point 10 (middle PM3 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="attack_force[11,1]" valueReference="554" description="x of the tendon force at attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="attack_force[11,2]" valueReference="555" description="y of the tendon force at attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="attack_force[11,3]" valueReference="556" description="z of the tendon force at attack point 11 (middle tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="attack_force[12,1]" valueReference="557" description="x of the tendon force at attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="attack_force[12,2]" valueReference="558" description="y of the tendon force at attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="attack_force[12,3]" valueReference="559" description="z of the tendon force at attack point 12 (ring palm bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="attack_force[13,1]" valueReference="560" description="x of the tendon force at attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="attack_force[13,2]" valueReference="561" description="y of the tendon force at attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="attack_force[13,3]" valueReference="562" description="z of the tendon force at attack point 13 (ring PP4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="attack_force[14,1]" valueReference="563" description="x of the tendon force at attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="attack_force[14,2]" valueReference="564" description="y of the tendon force at attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="attack_force[14,3]" valueReference="565" description="z of the tendon force at attack point 14 (ring PM4 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="attack_force[15,1]" valueReference="566" description="x of the tendon force at attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="attack_force[15,2]" valueReference="567" description="y of the tendon force at attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="attack_force[15,3]" valueReference="568" description="z of the tendon force at attack point 15 (ring tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="attack_force[16,1]" valueReference="569" description="x of the tendon force at attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="attack_force[16,2]" valueReference="570" description="y of the tendon force at attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="attack_force[16,3]" valueReference="571" description="z of the tendon force at attack point 16 (little MC5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="attack_force[17,1]" valueReference="572" description="x of the tendon force at attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="attack_force[17,2]" valueReference="573" description="y of the tendon force at attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="attack_force[17,3]" valueReference="574" description="z of the tendon force at attack point 17 (little PP5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="attack_force[18,1]" valueReference="575" description="x of the tendon force at attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="attack_force[18,2]" valueReference="576" description="y of the tendon force at attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="attack_force[18,3]" valueReference="577" description="z of the tendon force at attack point 18 (little PM5 bearing), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="attack_force[19,1]" valueReference="578" description="x of the tendon force at attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="attack_force[19,2]" valueReference="579" description="y of the tendon force at attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="attack_force[19,3]" valueReference="580" description="z of the tendon force at attack point 19 (little tip), palm frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="origin[1,1]" valueReference="581" description="x of the origin of link frame CMC1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="origin[1,2]" valueReference="582" description="y of the origin of link frame CMC1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="origin[1,3]" valueReference="583" description="z of the origin of link frame CMC1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="origin[2,1]" valueReference="584" description="x of the origin of link frame CMC1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="origin[2,2]" valueReference="585" description="y of the origin of link frame CMC1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="origin[2,3]" valueReference="586" description="z of the origin of link frame CMC1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="origin[3,1]" valueReference="587" description="x of the origin of link frame MCP1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="origin[3,2]" valueReference="588" description="y of the origin of link frame MCP1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="origin[3,3]" valueReference="589" description="z of the origin of link frame MCP1.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="origin[4,1]" valueReference="590" description="x of the origin of link frame MCP1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="origin[4,2]" valueReference="591" description="y of the origin of link frame MCP1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="origin[4,3]" valueReference="592" description="z of the origin of link frame MCP1.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="origin[5,1]" valueReference="593" description="x of the origin of link frame IP1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="origin[5,2]" valueReference="594" description="y of the origin of link frame IP1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="origin[5,3]" valueReference="595" description="z of the origin of link frame IP1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="origin[6,1]" valueReference="596" description="x of the origin of link frame MCP2.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="origin[6,2]" valueReference="597" description="y of the origin of link frame MCP2.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="origin[6,3]" valueReference="598" description="z of the origin of link frame MCP2.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="origin[7,1]" valueReference="599" description="x of the origin of link frame MCP2.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="origin[7,2]" valueReference="600" description="y of the origin of link frame MCP2.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="origin[7,3]" valueReference="601" description="z of the origin of link frame MCP2.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="origin[8,1]" valueReference="602" description="x of the origin of link frame PIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="origin[8,2]" valueReference="603" description="y of the origin of link frame PIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="origin[8,3]" valueReference="604" description="z of the origin of link frame PIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="origin[9,1]" valueReference="605" description="x of the origin of link frame DIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="origin[9,2]" valueReference="606" description="y of the origin of link frame DIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="origin[9,3]" valueReference="607" description="z of the origin of link frame DIP2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="origin[10,1]" valueReference="608" description="x of the origin of link frame MCP3.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="origin[10,2]" valueReference="609" description="y of the origin of link frame MCP3.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="origin[10,3]" valueReference="610" description="z of the origin of link frame MCP3.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="origin[11,1]" valueReference="611" description="x of the origin of link frame MCP3.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="origin[11,2]" valueReference="612" description="y of the origin of link frame MCP3.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="origin[11,3]" valueReference="613" description="z of the origin of link frame MCP3.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="origin[12,1]" valueReference="614" description="x of the origin of link frame PIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="origin[12,2]" valueReference="615" description="y of the origin of link frame PIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="origin[12,3]" valueReference="616" description="z of the origin of link frame PIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="origin[13,1]" valueReference="617" description="x of the origin of link frame DIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="origin[13,2]" valueReference="618" description="y of the origin of link frame DIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="origin[13,3]" valueReference="619" description="z of the origin of link frame DIP3 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="origin[14,1]" valueReference="620" description="x of the origin of link frame MCP4.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="origin[14,2]" valueReference="621" description="y of the origin of link frame MCP4.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="origin[14,3]" valueReference="622" description="z of the origin of link frame MCP4.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="origin[15,1]" valueReference="623" description="x of the origin of link frame MCP4.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="origin[15,2]" valueReference="624" description="y of the origin of link frame MCP4.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="origin[15,3]" valueReference="625" description="z of the origin of link frame MCP4.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="origin[16,1]" valueReference="626" description="x of the origin of link frame PIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="origin[16,2]" valueReference="627" description="y of the origin of link frame PIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="origin[16,3]" valueReference="628" description="z of the origin of link frame PIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="origin[17,1]" valueReference="629" description="x of the origin of link frame DIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="origin[17,2]" valueReference="630" description="y of the origin of link frame DIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="origin[17,3]" valueReference="631" description="z of the origin of link frame DIP4 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="origin[18,1]" valueReference="632" description="x of the origin of link frame IMC45 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="origin[18,2]" valueReference="633" description="y of the origin of link frame IMC45 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="origin[18,3]" valueReference="634" description="z of the origin of link frame IMC45 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="origin[19,1]" valueReference="635" description="x of the origin of link frame MCP5.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="origin[19,2]" valueReference="636" description="y of the origin of link frame MCP5.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="origin[19,3]" valueReference="637" description="z of the origin of link frame MCP5.1 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="origin[20,1]" valueReference="638" description="x of the origin of link frame MCP5.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="origin[20,2]" valueReference="639" description="y of the origin of link frame MCP5.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="origin[20,3]" valueReference="640" description="z of the origin of link frame MCP5.2 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="origin[21,1]" valueReference="641" description="x of the origin of link frame PIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="origin[21,2]" valueReference="642" description="y of the origin of link frame PIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="origin[21,3]" valueReference="643" description="z of the origin of link frame PIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="origin[22,1]" valueReference="644" description="x of the origin of link frame DIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="origin[22,2]" valueReference="645" description="y of the origin of link frame DIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="origin[22,3]" valueReference="646" description="z of the origin of link frame DIP5 (joint axis = its z), palm frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="orientation[1,1]" valueReference="647" description="Unit quaternion (w) of link frame CMC1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="orientation[1,2]" valueReference="648" description="Unit quaternion (x) of link frame CMC1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="orientation[1,3]" valueReference="649" description="Unit quaternion (y) of link frame CMC1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="orientation[1,4]" valueReference="650" description="Unit quaternion (z) of link frame CMC1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="orientation[2,1]" valueReference="651" description="Unit quaternion (w) of link frame CMC1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="orientation[2,2]" valueReference="652" description="Unit quaternion (x) of link frame CMC1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="orientation[2,3]" valueReference="653" description="Unit quaternion (y) of link frame CMC1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="orientation[2,4]" valueReference="654" description="Unit quaternion (z) of link frame CMC1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="orientation[3,1]" valueReference="655" description="Unit quaternion (w) of link frame MCP1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="orientation[3,2]" valueReference="656" description="Unit quaternion (x) of link frame MCP1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="orientation[3,3]" valueReference="657" description="Unit quaternion (y) of link frame MCP1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="orientation[3,4]" valueReference="658" description="Unit quaternion (z) of link frame MCP1.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="orientation[4,1]" valueReference="659" description="Unit quaternion (w) of link frame MCP1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="orientation[4,2]" valueReference="660" description="Unit quaternion (x) of link frame MCP1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="orientation[4,3]" valueReference="661" description="Unit quaternion (y) of link frame MCP1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="orientation[4,4]" valueReference="662" description="Unit quaternion (z) of link frame MCP1.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="orientation[5,1]" valueReference="663" description="Unit quaternion (w) of link frame IP1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="orientation[5,2]" valueReference="664" description="Unit quaternion (x) of link frame IP1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="orientation[5,3]" valueReference="665" description="Unit quaternion (y) of link frame IP1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="orientation[5,4]" valueReference="666" description="Unit quaternion (z) of link frame IP1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="orientation[6,1]" valueReference="667" description="Unit quaternion (w) of link frame MCP2.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="orientation[6,2]" valueReference="668" description="Unit quaternion (x) of link frame MCP2.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="orientation[6,3]" valueReference="669" description="Unit quaternion (y) of link frame MCP2.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="orientation[6,4]" valueReference="670" description="Unit quaternion (z) of link frame MCP2.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="orientation[7,1]" valueReference="671" description="Unit quaternion (w) of link frame MCP2.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="orientation[7,2]" valueReference="672" description="Unit quaternion (x) of link frame MCP2.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="orientation[7,3]" valueReference="673" description="Unit quaternion (y) of link frame MCP2.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="orientation[7,4]" valueReference="674" description="Unit quaternion (z) of link frame MCP2.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="orientation[8,1]" valueReference="675" description="Unit quaternion (w) of link frame PIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="orientation[8,2]" valueReference="676" description="Unit quaternion (x) of link frame PIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="orientation[8,3]" valueReference="677" description="Unit quaternion (y) of link frame PIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="orientation[8,4]" valueReference="678" description="Unit quaternion (z) of link frame PIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="orientation[9,1]" valueReference="679" description="Unit quaternion (w) of link frame DIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="orientation[9,2]" valueReference="680" description="Unit quaternion (x) of link frame DIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="orientation[9,3]" valueReference="681" description="Unit quaternion (y) of link frame DIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="orientation[9,4]" valueReference="682" description="Unit quaternion (z) of link frame DIP2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="orientation[10,1]" valueReference="683" description="Unit quaternion (w) of link frame MCP3.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="orientation[10,2]" valueReference="684" description="Unit quaternion (x) of link frame MCP3.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="orientation[10,3]" valueReference="685" description="Unit quaternion (y) of link frame MCP3.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="orientation[10,4]" valueReference="686" description="Unit quaternion (z) of link frame MCP3.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="orientation[11,1]" valueReference="687" description="Unit quaternion (w) of link frame MCP3.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="orientation[11,2]" valueReference="688" description="Unit quaternion (x) of link frame MCP3.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="orientation[11,3]" valueReference="689" description="Unit quaternion (y) of link frame MCP3.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="orientation[11,4]" valueReference="690" description="Unit quaternion (z) of link frame MCP3.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="orientation[12,1]" valueReference="691" description="Unit quaternion (w) of link frame PIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="orientation[12,2]" valueReference="692" description="Unit quaternion (x) of link frame PIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="orientation[12,3]" valueReference="693" description="Unit quaternion (y) of link frame PIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="orientation[12,4]" valueReference="694" description="Unit quaternion (z) of link frame PIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="orientation[13,1]" valueReference="695" description="Unit quaternion (w) of link frame DIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="orientation[13,2]" valueReference="696" description="Unit quaternion (x) of link frame DIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="orientation[13,3]" valueReference="697" description="Unit quaternion (y) of link frame DIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="orientation[13,4]" valueReference="698" description="Unit quaternion (z) of link frame DIP3 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="orientation[14,1]" valueReference="699" description="Unit quaternion (w) of link frame MCP4.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="orientation[14,2]" valueReference="700" description="Unit quaternion (x) of link frame MCP4.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="orientation[14,3]" valueReference="701" description="Unit quaternion (y) of link frame MCP4.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="orientation[14,4]" valueReference="702" description="Unit quaternion (z) of link frame MCP4.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="orientation[15,1]" valueReference="703" description="Unit quaternion (w) of link frame MCP4.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="orientation[15,2]" valueReference="704" description="Unit quaternion (x) of link frame MCP4.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="orientation[15,3]" valueReference="705" description="Unit quaternion (y) of link frame MCP4.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="orientation[15,4]" valueReference="706" description="Unit quaternion (z) of link frame MCP4.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="orientation[16,1]" valueReference="707" description="Unit quaternion (w) of link frame PIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="orientation[16,2]" valueReference="708" description="Unit quaternion (x) of link frame PIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="orientation[16,3]" valueReference="709" description="Unit quaternion (y) of link frame PIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="orientation[16,4]" valueReference="710" description="Unit quaternion (z) of link frame PIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="orientation[17,1]" valueReference="711" description="Unit quaternion (w) of link frame DIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="orientation[17,2]" valueReference="712" description="Unit quaternion (x) of link frame DIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="orientation[17,3]" valueReference="713" description="Unit quaternion (y) of link frame DIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="orientation[17,4]" valueReference="714" description="Unit quaternion (z) of link frame DIP4 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="orientation[18,1]" valueReference="715" description="Unit quaternion (w) of link frame IMC45 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="orientation[18,2]" valueReference="716" description="Unit quaternion (x) of link frame IMC45 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="orientation[18,3]" valueReference="717" description="Unit quaternion (y) of link frame IMC45 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="orientation[18,4]" valueReference="718" description="Unit quaternion (z) of link frame IMC45 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="orientation[19,1]" valueReference="719" description="Unit quaternion (w) of link frame MCP5.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="orientation[19,2]" valueReference="720" description="Unit quaternion (x) of link frame MCP5.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="orientation[19,3]" valueReference="721" description="Unit quaternion (y) of link frame MCP5.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="orientation[19,4]" valueReference="722" description="Unit quaternion (z) of link frame MCP5.1 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="orientation[20,1]" valueReference="723" description="Unit quaternion (w) of link frame MCP5.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="orientation[20,2]" valueReference="724" description="Unit quaternion (x) of link frame MCP5.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="orientation[20,3]" valueReference="725" description="Unit quaternion (y) of link frame MCP5.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="orientation[20,4]" valueReference="726" description="Unit quaternion (z) of link frame MCP5.2 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="orientation[21,1]" valueReference="727" description="Unit quaternion (w) of link frame PIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="orientation[21,2]" valueReference="728" description="Unit quaternion (x) of link frame PIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="orientation[21,3]" valueReference="729" description="Unit quaternion (y) of link frame PIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="orientation[21,4]" valueReference="730" description="Unit quaternion (z) of link frame PIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="orientation[22,1]" valueReference="731" description="Unit quaternion (w) of link frame DIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="orientation[22,2]" valueReference="732" description="Unit quaternion (x) of link frame DIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="orientation[22,3]" valueReference="733" description="Unit quaternion (y) of link frame DIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="orientation[22,4]" valueReference="734" description="Unit quaternion (z) of link frame DIP5 in the palm frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="attack_force_magnitude[1]" valueReference="735" description="Magnitude of the tendon&apos;s force on the hand at attack point 1 (thumb MC1 bearing), the norm of attack_force[1,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="attack_force_magnitude[2]" valueReference="736" description="Magnitude of the tendon&apos;s force on the hand at attack point 2 (thumb PP1 bearing), the norm of attack_force[2,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="attack_force_magnitude[3]" valueReference="737" description="Magnitude of the tendon&apos;s force on the hand at attack point 3 (thumb tip), the norm of attack_force[3,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="attack_force_magnitude[4]" valueReference="738" description="Magnitude of the tendon&apos;s force on the hand at attack point 4 (index palm bearing), the norm of attack_force[4,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="attack_force_magnitude[5]" valueReference="739" description="Magnitude of the tendon&apos;s force on the hand at attack point 5 (index PP2 bearing), the norm of attack_force[5,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="attack_force_magnitude[6]" valueReference="740" description="Magnitude of the tendon&apos;s force on the hand at attack point 6 (index PM2 bearing), the norm of attack_force[6,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="attack_force_magnitude[7]" valueReference="741" description="Magnitude of the tendon&apos;s force on the hand at attack point 7 (index tip), the norm of attack_force[7,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="attack_force_magnitude[8]" valueReference="742" description="Magnitude of the tendon&apos;s force on the hand at attack point 8 (middle palm bearing), the norm of attack_force[8,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="attack_force_magnitude[9]" valueReference="743" description="Magnitude of the tendon&apos;s force on the hand at attack point 9 (middle PP3 bearing), the norm of attack_force[9,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="attack_force_magnitude[10]" valueReference="744" description="Magnitude of the tendon&apos;s force on the hand at attack point 10 (middle PM3 bearing), the norm of attack_force[10,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="attack_force_magnitude[11]" valueReference="745" description="Magnitude of the tendon&apos;s force on the hand at attack point 11 (middle tip), the norm of attack_force[11,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="attack_force_magnitude[12]" valueReference="746" description="Magnitude of the tendon&apos;s force on the hand at attack point 12 (ring palm bearing), the norm of attack_force[12,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="attack_force_magnitude[13]" valueReference="747" description="Magnitude of the tendon&apos;s force on the hand at attack point 13 (ring PP4 bearing), the norm of attack_force[13,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="attack_force_magnitude[14]" valueReference="748" description="Magnitude of the tendon&apos;s force on the hand at attack point 14 (ring PM4 bearing), the norm of attack_force[14,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="attack_force_magnitude[15]" valueReference="749" description="Magnitude of the tendon&apos;s force on the hand at attack point 15 (ring tip), the norm of attack_force[15,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="attack_force_magnitude[16]" valueReference="750" description="Magnitude of the tendon&apos;s force on the hand at attack point 16 (little MC5 bearing), the norm of attack_force[16,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="attack_force_magnitude[17]" valueReference="751" description="Magnitude of the tendon&apos;s force on the hand at attack point 17 (little PP5 bearing), the norm of attack_force[17,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="attack_force_magnitude[18]" valueReference="752" description="Magnitude of the tendon&apos;s force on the hand at attack point 18 (little PM5 bearing), the norm of attack_force[18,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="attack_force_magnitude[19]" valueReference="753" description="Magnitude of the tendon&apos;s force on the hand at attack point 19 (little tip), the norm of attack_force[19,1..3]" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="substeps" valueReference="0" description="Number of RK4 substeps the last doStep took" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="limit_active[1]" valueReference="1" description="CMC1.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="limit_active[2]" valueReference="2" description="CMC1.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="limit_active[3]" valueReference="3" description="MCP1.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="limit_active[4]" valueReference="4" description="MCP1.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="limit_active[5]" valueReference="5" description="IP1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="limit_active[6]" valueReference="6" description="MCP2.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="limit_active[7]" valueReference="7" description="MCP2.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="limit_active[8]" valueReference="8" description="PIP2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="limit_active[9]" valueReference="9" description="DIP2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="limit_active[10]" valueReference="10" description="MCP3.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="limit_active[11]" valueReference="11" description="MCP3.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="limit_active[12]" valueReference="12" description="PIP3 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="limit_active[13]" valueReference="13" description="DIP3 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="limit_active[14]" valueReference="14" description="MCP4.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="limit_active[15]" valueReference="15" description="MCP4.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="limit_active[16]" valueReference="16" description="PIP4 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="limit_active[17]" valueReference="17" description="DIP4 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="limit_active[18]" valueReference="18" description="IMC45 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="limit_active[19]" valueReference="19" description="MCP5.1 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="limit_active[20]" valueReference="20" description="MCP5.2 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="limit_active[21]" valueReference="21" description="PIP5 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="limit_active[22]" valueReference="22" description="DIP5 is beyond a limit (the wall acts)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="parameter_set" valueReference="1" description="Parameter set: anatomical (1), the shipped defaults; paper_fit (2): The tendon geometry fitted to the paper&apos;s outcomes (section IV-B and Fig. 12: the hand nearly closed at 180 N, no further change above it, the PIP falling back) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: tendon.bearing_height = 0.016, tendon.metacarpal_fraction = 0.6, tendon.tip_height = 0.005. With paper_fit, a covered parameter still at its anatomical start value takes the fitted value; one set to any other value keeps it" causality="parameter" variability="fixed">
      <Enumeration declaredType="ParameterSet" min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="body_height" valueReference="754" description="Body height (stature), used with scaling = from_body; default 1.753 m, where the ANSUR II line gives the default hand_length 0.193 m; allowed: every stature of ANSUR II (1.409-1.993 m) with a margin" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1.4E0" max="2.1E0" start="1.753E0"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="scaling" valueReference="2" description="Where hand_length comes from: explicit (1), the parameter hand_length; from_body (2), body_height by the least-squares line of hand length on stature over the 6068 subjects of ANSUR II (Gordon et al. 2014, NATICK/TR-15/007), hand_length = 0.0225 m + 0.097285 body_height. derived.hand_length shows the value used" causality="parameter" variability="fixed">
      <Enumeration declaredType="Scaling" min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="derived.hand_length" valueReference="755" description="Hand length as the model uses it: hand_length with scaling = explicit, from body_height with from_body; scales every length" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="782"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
