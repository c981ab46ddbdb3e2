<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Astronaut" guid="{220b25d5-e2a8-a866-a090-d81bd4d79b8e}" description="The astronaut&apos;s intent for the STAMAS leg: a walking pattern (Fourier fit to Winter&apos;s gait data) tracked by PD control, constant and ramped joint torques, or compliant walking (feed-forward gait torques plus low-gain PD tracking)" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Astronaut" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="RotationalStiffness">
      <Real quantity="RotationalSpringConstant" unit="N.m/rad"/>
    </SimpleType>
    <SimpleType name="RotationalDamping">
      <Real quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    </SimpleType>
    <SimpleType name="Mode">
      <Enumeration>
        <Item name="walking" value="1" description="Gait pattern (Fourier fit to Winter&apos;s data) tracked by PD control"/>
        <Item name="constant_torques" value="2" description="Constant joint torques tau_constant, ramped in, plus the linear ramp tau_ramp and posture control"/>
        <Item name="compliant_walking" value="3" description="The gait driven by the feed-forward torque pattern plus compliant_gain of the PD tracking"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LegJoint">
      <Enumeration>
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
    <ScalarVariable name="period" valueReference="0" description="Gait period" causality="parameter" variability="tunable">
      <Real declaredType="Time" unit="s" min="1E-1" max="100.0" start="9.87E-1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="hip_flexion_fourier[1]" valueReference="1" description="Fourier coefficient 1 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.2583823906879116E-1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="hip_flexion_fourier[2]" valueReference="2" description="Fourier coefficient 2 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.8570303241219668E-1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="hip_flexion_fourier[3]" valueReference="3" description="Fourier coefficient 3 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.1763519158441782E-1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="hip_flexion_fourier[4]" valueReference="4" description="Fourier coefficient 4 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.789330790257943E-2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="hip_flexion_fourier[5]" valueReference="5" description="Fourier coefficient 5 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.5430183815484885E-2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="hip_flexion_fourier[6]" valueReference="6" description="Fourier coefficient 6 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.5533430342749533E-2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="hip_flexion_fourier[7]" valueReference="7" description="Fourier coefficient 7 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.752457891787808E-2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="hip_flexion_fourier[8]" valueReference="8" description="Fourier coefficient 8 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.9670597283903604E-3"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="hip_flexion_fourier[9]" valueReference="9" description="Fourier coefficient 9 of the hip flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.2689280275926286E-3"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="knee_flexion_fourier[1]" valueReference="10" description="Fourier coefficient 1 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.8013271108436497E-1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="knee_flexion_fourier[2]" valueReference="11" description="Fourier coefficient 2 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.3107422682477415E-1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="knee_flexion_fourier[3]" valueReference="12" description="Fourier coefficient 3 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.377212102609028E-1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="knee_flexion_fourier[4]" valueReference="13" description="Fourier coefficient 4 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.2968532956245377E-1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="knee_flexion_fourier[5]" valueReference="14" description="Fourier coefficient 5 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5969762655748115E-1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="knee_flexion_fourier[6]" valueReference="15" description="Fourier coefficient 6 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.9198621771937625E-3"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="knee_flexion_fourier[7]" valueReference="16" description="Fourier coefficient 7 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="6.736970912698112E-2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="knee_flexion_fourier[8]" valueReference="17" description="Fourier coefficient 8 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.8675022996339326E-2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="knee_flexion_fourier[9]" valueReference="18" description="Fourier coefficient 9 of the knee flexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.780235837034216E-2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[1]" valueReference="19" description="Fourier coefficient 1 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="4.4331363000655974E-2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[2]" valueReference="20" description="Fourier coefficient 2 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5533430342749533E-2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[3]" valueReference="21" description="Fourier coefficient 3 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.349139511791617E-1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[4]" valueReference="22" description="Fourier coefficient 4 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="6.335545184739416E-2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[5]" valueReference="23" description="Fourier coefficient 5 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.6406094968746698E-1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[6]" valueReference="24" description="Fourier coefficient 6 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.305800926062762E-2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[7]" valueReference="25" description="Fourier coefficient 7 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948964E-3"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[8]" valueReference="26" description="Fourier coefficient 8 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="5.672320068981571E-2"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[9]" valueReference="27" description="Fourier coefficient 9 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.6929693744344994E-2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[10]" valueReference="28" description="Fourier coefficient 10 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.0471975511965976E-2"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[11]" valueReference="29" description="Fourier coefficient 11 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.9845130209103034E-2"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[12]" valueReference="30" description="Fourier coefficient 12 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.0245819323134222E-2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="ankle_dorsiflexion_fourier[13]" valueReference="31" description="Fourier coefficient 13 of the ankle dorsiflexion gait angle, order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.1519173063162575E-2"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="hip_sign" valueReference="32" description="Sign from gait-lab hip flexion to the leg joint angle (+1 or -1)" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="knee_sign" valueReference="33" description="Sign from gait-lab knee flexion to the leg joint angle (+1 or -1)" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="-1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="ankle_sign" valueReference="34" description="Sign from gait-lab ankle dorsiflexion to the leg joint angle (+1 or -1)" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ramp_time" valueReference="35" description="Time over which the reference blends from hold_pose into the gait" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="hold_pose[1]" valueReference="36" description="Angle held by joint 1 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="hold_pose[2]" valueReference="37" description="Angle held by joint 2 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hold_pose[3]" valueReference="38" description="Angle held by joint 3 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hold_pose[4]" valueReference="39" description="Angle held by joint 4 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="hold_pose[5]" valueReference="40" description="Angle held by joint 5 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="hold_pose[6]" valueReference="41" description="Angle held by joint 6 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="hold_pose[7]" valueReference="42" description="Angle held by joint 7 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.141592653589793E-1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="hold_pose[8]" valueReference="43" description="Angle held by joint 8 when the gait does not drive it" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="kp[1]" valueReference="44" description="Proportional gain of the human&apos;s PD control of joint 1" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="kp[2]" valueReference="45" description="Proportional gain of the human&apos;s PD control of joint 2" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="kp[3]" valueReference="46" description="Proportional gain of the human&apos;s PD control of joint 3" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="kp[4]" valueReference="47" description="Proportional gain of the human&apos;s PD control of joint 4" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="kp[5]" valueReference="48" description="Proportional gain of the human&apos;s PD control of joint 5" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="kp[6]" valueReference="49" description="Proportional gain of the human&apos;s PD control of joint 6" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="kp[7]" valueReference="50" description="Proportional gain of the human&apos;s PD control of joint 7" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="kp[8]" valueReference="51" description="Proportional gain of the human&apos;s PD control of joint 8" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="kd[1]" valueReference="52" description="Derivative gain of the human&apos;s PD control of joint 1" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="kd[2]" valueReference="53" description="Derivative gain of the human&apos;s PD control of joint 2" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="kd[3]" valueReference="54" description="Derivative gain of the human&apos;s PD control of joint 3" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="kd[4]" valueReference="55" description="Derivative gain of the human&apos;s PD control of joint 4" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="8.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="kd[5]" valueReference="56" description="Derivative gain of the human&apos;s PD control of joint 5" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="5E-2"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="kd[6]" valueReference="57" description="Derivative gain of the human&apos;s PD control of joint 6" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="5E-1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="kd[7]" valueReference="58" description="Derivative gain of the human&apos;s PD control of joint 7" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="3E-1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="kd[8]" valueReference="59" description="Derivative gain of the human&apos;s PD control of joint 8" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="tau_max[1]" valueReference="60" description="Saturation of the human&apos;s PD torque at joint 1" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tau_max[2]" valueReference="61" description="Saturation of the human&apos;s PD torque at joint 2" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tau_max[3]" valueReference="62" description="Saturation of the human&apos;s PD torque at joint 3" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="tau_max[4]" valueReference="63" description="Saturation of the human&apos;s PD torque at joint 4" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="tau_max[5]" valueReference="64" description="Saturation of the human&apos;s PD torque at joint 5" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="tau_max[6]" valueReference="65" description="Saturation of the human&apos;s PD torque at joint 6" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="tau_max[7]" valueReference="66" description="Saturation of the human&apos;s PD torque at joint 7" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="tau_max[8]" valueReference="67" description="Saturation of the human&apos;s PD torque at joint 8" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="tau_constant[1]" valueReference="68" description="Human torque at joint 1 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="tau_constant[2]" valueReference="69" description="Human torque at joint 2 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="tau_constant[3]" valueReference="70" description="Human torque at joint 3 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="tau_constant[4]" valueReference="71" description="Human torque at joint 4 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="tau_constant[5]" valueReference="72" description="Human torque at joint 5 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="tau_constant[6]" valueReference="73" description="Human torque at joint 6 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="tau_constant[7]" valueReference="74" description="Human torque at joint 7 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="tau_constant[8]" valueReference="75" description="Human torque at joint 8 in constant-torque mode" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="hold_kp[1]" valueReference="76" description="Constant-torque mode: posture stiffness holding joint 1 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="hold_kp[2]" valueReference="77" description="Constant-torque mode: posture stiffness holding joint 2 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="hold_kp[3]" valueReference="78" description="Constant-torque mode: posture stiffness holding joint 3 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="hold_kp[4]" valueReference="79" description="Constant-torque mode: posture stiffness holding joint 4 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="hold_kp[5]" valueReference="80" description="Constant-torque mode: posture stiffness holding joint 5 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="hold_kp[6]" valueReference="81" description="Constant-torque mode: posture stiffness holding joint 6 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="hold_kp[7]" valueReference="82" description="Constant-torque mode: posture stiffness holding joint 7 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="hold_kp[8]" valueReference="83" description="Constant-torque mode: posture stiffness holding joint 8 at hold_pose" causality="parameter" variability="tunable">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="hold_kd[1]" valueReference="84" description="Constant-torque mode: posture damping of joint 1" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="hold_kd[2]" valueReference="85" description="Constant-torque mode: posture damping of joint 2" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="hold_kd[3]" valueReference="86" description="Constant-torque mode: posture damping of joint 3" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="hold_kd[4]" valueReference="87" description="Constant-torque mode: posture damping of joint 4" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="hold_kd[5]" valueReference="88" description="Constant-torque mode: posture damping of joint 5" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="hold_kd[6]" valueReference="89" description="Constant-torque mode: posture damping of joint 6" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="hold_kd[7]" valueReference="90" description="Constant-torque mode: posture damping of joint 7" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="hold_kd[8]" valueReference="91" description="Constant-torque mode: posture damping of joint 8" causality="parameter" variability="tunable">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="q[1]" valueReference="92" description="Leg joint angle 1 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="q[2]" valueReference="93" description="Leg joint angle 2 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="q[3]" valueReference="94" description="Leg joint angle 3 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="q[4]" valueReference="95" description="Leg joint angle 4 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="q[5]" valueReference="96" description="Leg joint angle 5 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="q[6]" valueReference="97" description="Leg joint angle 6 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="q[7]" valueReference="98" description="Leg joint angle 7 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="q[8]" valueReference="99" description="Leg joint angle 8 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.283185307179586E0" max="6.283185307179586E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="qd[1]" valueReference="100" description="Leg joint velocity 1 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="qd[2]" valueReference="101" description="Leg joint velocity 2 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="qd[3]" valueReference="102" description="Leg joint velocity 3 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="qd[4]" valueReference="103" description="Leg joint velocity 4 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="qd[5]" valueReference="104" description="Leg joint velocity 5 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="qd[6]" valueReference="105" description="Leg joint velocity 6 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="qd[7]" valueReference="106" description="Leg joint velocity 7 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="qd[8]" valueReference="107" description="Leg joint velocity 8 (from the leg)" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="tau_human[1]" valueReference="108" description="Human joint torque at joint 1 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="tau_human[2]" valueReference="109" description="Human joint torque at joint 2 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="tau_human[3]" valueReference="110" description="Human joint torque at joint 3 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="tau_human[4]" valueReference="111" description="Human joint torque at joint 4 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="tau_human[5]" valueReference="112" description="Human joint torque at joint 5 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="tau_human[6]" valueReference="113" description="Human joint torque at joint 6 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="tau_human[7]" valueReference="114" description="Human joint torque at joint 7 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="tau_human[8]" valueReference="115" description="Human joint torque at joint 8 (to the leg)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="q_ref[1]" valueReference="116" description="Reference angle of joint 1 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="q_ref[2]" valueReference="117" description="Reference angle of joint 2 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="q_ref[3]" valueReference="118" description="Reference angle of joint 3 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="q_ref[4]" valueReference="119" description="Reference angle of joint 4 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="q_ref[5]" valueReference="120" description="Reference angle of joint 5 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="q_ref[6]" valueReference="121" description="Reference angle of joint 6 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="q_ref[7]" valueReference="122" description="Reference angle of joint 7 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="q_ref[8]" valueReference="123" description="Reference angle of joint 8 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="qd_ref[1]" valueReference="124" description="Reference velocity of joint 1 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="qd_ref[2]" valueReference="125" description="Reference velocity of joint 2 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="qd_ref[3]" valueReference="126" description="Reference velocity of joint 3 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="qd_ref[4]" valueReference="127" description="Reference velocity of joint 4 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="qd_ref[5]" valueReference="128" description="Reference velocity of joint 5 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="qd_ref[6]" valueReference="129" description="Reference velocity of joint 6 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="qd_ref[7]" valueReference="130" description="Reference velocity of joint 7 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="qd_ref[8]" valueReference="131" description="Reference velocity of joint 8 (walking mode)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="mode" valueReference="0" description="walking (PD tracking of the gait), constant_torques, or compliant_walking (feed-forward gait torques plus low-gain PD tracking)" causality="parameter" variability="tunable">
      <Enumeration declaredType="Mode" min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="hip_joint" valueReference="1" description="Leg joint driven by the hip flexion gait angle" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegJoint" min="1" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="knee_joint" valueReference="2" description="Leg joint driven by the knee flexion gait angle" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegJoint" min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="ankle_joint" valueReference="3" description="Leg joint driven by the ankle dorsiflexion gait angle" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegJoint" min="1" max="8" start="6"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="hip_torque_fourier[1]" valueReference="132" description="Compliant walking: Fourier coefficient 1 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.7967E0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="hip_torque_fourier[2]" valueReference="133" description="Compliant walking: Fourier coefficient 2 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.65627E1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="hip_torque_fourier[3]" valueReference="134" description="Compliant walking: Fourier coefficient 3 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-5.5021E0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="hip_torque_fourier[4]" valueReference="135" description="Compliant walking: Fourier coefficient 4 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-4.41166E1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="hip_torque_fourier[5]" valueReference="136" description="Compliant walking: Fourier coefficient 5 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.4839E0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="hip_torque_fourier[6]" valueReference="137" description="Compliant walking: Fourier coefficient 6 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="5.426E0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="hip_torque_fourier[7]" valueReference="138" description="Compliant walking: Fourier coefficient 7 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="9.9179E0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="hip_torque_fourier[8]" valueReference="139" description="Compliant walking: Fourier coefficient 8 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-4.3584E0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="hip_torque_fourier[9]" valueReference="140" description="Compliant walking: Fourier coefficient 9 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.9372E0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="hip_torque_fourier[10]" valueReference="141" description="Compliant walking: Fourier coefficient 10 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.976E-1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="hip_torque_fourier[11]" valueReference="142" description="Compliant walking: Fourier coefficient 11 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.6881E0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="hip_torque_fourier[12]" valueReference="143" description="Compliant walking: Fourier coefficient 12 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.3093E0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="hip_torque_fourier[13]" valueReference="144" description="Compliant walking: Fourier coefficient 13 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.1528E0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="hip_torque_fourier[14]" valueReference="145" description="Compliant walking: Fourier coefficient 14 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="6.102E-1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="hip_torque_fourier[15]" valueReference="146" description="Compliant walking: Fourier coefficient 15 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.1822E0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="hip_torque_fourier[16]" valueReference="147" description="Compliant walking: Fourier coefficient 16 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="5.317E-1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="hip_torque_fourier[17]" valueReference="148" description="Compliant walking: Fourier coefficient 17 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.1655E0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="hip_torque_fourier[18]" valueReference="149" description="Compliant walking: Fourier coefficient 18 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="7.899E-1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="hip_torque_fourier[19]" valueReference="150" description="Compliant walking: Fourier coefficient 19 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="8.067E-1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="hip_torque_fourier[20]" valueReference="151" description="Compliant walking: Fourier coefficient 20 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="8.049E-1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="hip_torque_fourier[21]" valueReference="152" description="Compliant walking: Fourier coefficient 21 of the feed-forward hip torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="5.195E-1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="knee_torque_fourier[1]" valueReference="153" description="Compliant walking: Fourier coefficient 1 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.0304E0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="knee_torque_fourier[2]" valueReference="154" description="Compliant walking: Fourier coefficient 2 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-4.9267E0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="knee_torque_fourier[3]" valueReference="155" description="Compliant walking: Fourier coefficient 3 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-4.968E-1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="knee_torque_fourier[4]" valueReference="156" description="Compliant walking: Fourier coefficient 4 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.42798E1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="knee_torque_fourier[5]" valueReference="157" description="Compliant walking: Fourier coefficient 5 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.078E-1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="knee_torque_fourier[6]" valueReference="158" description="Compliant walking: Fourier coefficient 6 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="4.8985E0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="knee_torque_fourier[7]" valueReference="159" description="Compliant walking: Fourier coefficient 7 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="4.4522E0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="knee_torque_fourier[8]" valueReference="160" description="Compliant walking: Fourier coefficient 8 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="9.44E-2"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="knee_torque_fourier[9]" valueReference="161" description="Compliant walking: Fourier coefficient 9 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-4.2462E0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="knee_torque_fourier[10]" valueReference="162" description="Compliant walking: Fourier coefficient 10 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.52E-2"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="knee_torque_fourier[11]" valueReference="163" description="Compliant walking: Fourier coefficient 11 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.6066E0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="knee_torque_fourier[12]" valueReference="164" description="Compliant walking: Fourier coefficient 12 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="4.799E-1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="knee_torque_fourier[13]" valueReference="165" description="Compliant walking: Fourier coefficient 13 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.0715E0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="knee_torque_fourier[14]" valueReference="166" description="Compliant walking: Fourier coefficient 14 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.564E-1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="knee_torque_fourier[15]" valueReference="167" description="Compliant walking: Fourier coefficient 15 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.0202E0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="knee_torque_fourier[16]" valueReference="168" description="Compliant walking: Fourier coefficient 16 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-3.106E-1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="knee_torque_fourier[17]" valueReference="169" description="Compliant walking: Fourier coefficient 17 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.561E0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="knee_torque_fourier[18]" valueReference="170" description="Compliant walking: Fourier coefficient 18 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-6.604E-1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="knee_torque_fourier[19]" valueReference="171" description="Compliant walking: Fourier coefficient 19 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.3821E0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="knee_torque_fourier[20]" valueReference="172" description="Compliant walking: Fourier coefficient 20 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-9.072E-1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="knee_torque_fourier[21]" valueReference="173" description="Compliant walking: Fourier coefficient 21 of the feed-forward knee torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-9.305E-1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="ankle_torque_fourier[1]" valueReference="174" description="Compliant walking: Fourier coefficient 1 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.0149E0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="ankle_torque_fourier[2]" valueReference="175" description="Compliant walking: Fourier coefficient 2 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.646E-1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="ankle_torque_fourier[3]" valueReference="176" description="Compliant walking: Fourier coefficient 3 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="7.516E-1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="ankle_torque_fourier[4]" valueReference="177" description="Compliant walking: Fourier coefficient 4 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-2.972E-1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="ankle_torque_fourier[5]" valueReference="178" description="Compliant walking: Fourier coefficient 5 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.5534E0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="ankle_torque_fourier[6]" valueReference="179" description="Compliant walking: Fourier coefficient 6 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-6.085E-1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="ankle_torque_fourier[7]" valueReference="180" description="Compliant walking: Fourier coefficient 7 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.684E-1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="ankle_torque_fourier[8]" valueReference="181" description="Compliant walking: Fourier coefficient 8 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-9.79E-2"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="ankle_torque_fourier[9]" valueReference="182" description="Compliant walking: Fourier coefficient 9 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-3.08E-2"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="ankle_torque_fourier[10]" valueReference="183" description="Compliant walking: Fourier coefficient 10 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-6.09E-2"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="ankle_torque_fourier[11]" valueReference="184" description="Compliant walking: Fourier coefficient 11 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.775E-1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="ankle_torque_fourier[12]" valueReference="185" description="Compliant walking: Fourier coefficient 12 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-3.54E-2"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="ankle_torque_fourier[13]" valueReference="186" description="Compliant walking: Fourier coefficient 13 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="-1.701E-1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="ankle_torque_fourier[14]" valueReference="187" description="Compliant walking: Fourier coefficient 14 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="2.685E-1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="ankle_torque_fourier[15]" valueReference="188" description="Compliant walking: Fourier coefficient 15 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="7.3E-3"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="ankle_torque_fourier[16]" valueReference="189" description="Compliant walking: Fourier coefficient 16 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.494E-1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="ankle_torque_fourier[17]" valueReference="190" description="Compliant walking: Fourier coefficient 17 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="8.84E-2"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="ankle_torque_fourier[18]" valueReference="191" description="Compliant walking: Fourier coefficient 18 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.381E-1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="ankle_torque_fourier[19]" valueReference="192" description="Compliant walking: Fourier coefficient 19 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="1.462E-1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="ankle_torque_fourier[20]" valueReference="193" description="Compliant walking: Fourier coefficient 20 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="8.65E-2"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="ankle_torque_fourier[21]" valueReference="194" description="Compliant walking: Fourier coefficient 21 of the feed-forward ankle torque (leg joint sign), order a0, a1, b1, a2, b2, ..." causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="-1000.0" max="1000.0" start="8.38E-2"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="compliant_gain" valueReference="195" description="Compliant walking: fraction of kp and kd used for tracking on top of the feed-forward torques (1)" causality="parameter" variability="tunable">
      <Real min="0.0" max="1.0" start="3E-1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="tau_ramp[1]" valueReference="196" description="Constant-torque mode: torque at joint 1 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="tau_ramp[2]" valueReference="197" description="Constant-torque mode: torque at joint 2 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="tau_ramp[3]" valueReference="198" description="Constant-torque mode: torque at joint 3 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="tau_ramp[4]" valueReference="199" description="Constant-torque mode: torque at joint 4 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="tau_ramp[5]" valueReference="200" description="Constant-torque mode: torque at joint 5 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="tau_ramp[6]" valueReference="201" description="Constant-torque mode: torque at joint 6 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="tau_ramp[7]" valueReference="202" description="Constant-torque mode: torque at joint 7 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="tau_ramp[8]" valueReference="203" description="Constant-torque mode: torque at joint 8 reached by the linear ramp (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="tau_ramp_start" valueReference="204" description="Constant-torque mode: time at which the linear torque ramp tau_ramp starts" causality="parameter" variability="tunable">
      <Real declaredType="Time" unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="tau_ramp_duration" valueReference="205" description="Constant-torque mode: duration of the linear torque ramp tau_ramp" causality="parameter" variability="tunable">
      <Real declaredType="Time" unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
