<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Leg" guid="{a6d77619-80f3-3cf9-7578-4b9caed221c6}" description="STAMAS astronaut leg (8 joints, Table I/II of the paper) with passive joints, breakable range-of-motion walls and the leg exercise device: elastic bands with SMA actuators (SEBS), ankle lateral actuation (ALAS) and electroactive polymer bands (EAPB)" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="24">
  <ModelExchange modelIdentifier="Leg" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Leg" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="5.729577951308232E1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/V2">
      <BaseUnit kg="-1" m="-3" s="4" A="2"/>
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
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
      <DisplayUnit name="kV" factor="1E-3"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-2.7315E2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="Ohm.m">
      <BaseUnit kg="1" m="3" s="-3" A="-2"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/m">
      <BaseUnit kg="1" m="1" s="-3"/>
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
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Inertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Energy">
      <Real quantity="Energy" unit="J"/>
    </SimpleType>
    <SimpleType name="Voltage">
      <Real quantity="Voltage" unit="V"/>
    </SimpleType>
    <SimpleType name="RotationalStiffness">
      <Real quantity="RotationalSpringConstant" unit="N.m/rad"/>
    </SimpleType>
    <SimpleType name="RotationalDamping">
      <Real quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Temperature">
      <Real quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="rk4" value="1" description="Classical RK4 on a fixed grid of max_step (constant cost, for real time)"/>
        <Item name="dormand_prince" value="2" description="Adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks (robust when broken joints let the leg reach stiff poses)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LegJoint">
      <Enumeration>
        <Item name="hip_adduction" value="1" description="Joint 1 (hip_adduction, Table I order)"/>
        <Item name="hip_rotation" value="2" description="Joint 2 (hip_rotation, Table I order)"/>
        <Item name="hip_flexion" value="3" description="Joint 3 (hip_flexion, Table I order)"/>
        <Item name="knee_flexion" value="4" description="Joint 4 (knee_flexion, Table I order)"/>
        <Item name="ankle_adduction" value="5" description="Joint 5 (ankle_adduction, Table I order)"/>
        <Item name="ankle_flexion" value="6" description="Joint 6 (ankle_flexion, Table I order)"/>
        <Item name="ankle_rotation" value="7" description="Joint 7 (ankle_rotation, Table I order)"/>
        <Item name="toe_flexion" value="8" description="Joint 8 (toe_flexion, Table I order)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LegLink">
      <Enumeration>
        <Item name="link1" value="1" description="Link 1, moved by joint 1 (hip_adduction)"/>
        <Item name="link2" value="2" description="Link 2, moved by joint 2 (hip_rotation)"/>
        <Item name="link3" value="3" description="Link 3, moved by joint 3 (hip_flexion)"/>
        <Item name="link4" value="4" description="Link 4, moved by joint 4 (knee_flexion)"/>
        <Item name="link5" value="5" description="Link 5, moved by joint 5 (ankle_adduction)"/>
        <Item name="link6" value="6" description="Link 6, moved by joint 6 (ankle_flexion)"/>
        <Item name="link7" value="7" description="Link 7, moved by joint 7 (ankle_rotation)"/>
        <Item name="link8" value="8" description="Link 8, moved by joint 8 (toe_flexion)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ForceLink">
      <Enumeration>
        <Item name="none" value="0" description="No external force"/>
        <Item name="link1" value="1" description="Link 1, moved by joint 1 (hip_adduction)"/>
        <Item name="link2" value="2" description="Link 2, moved by joint 2 (hip_rotation)"/>
        <Item name="link3" value="3" description="Link 3, moved by joint 3 (hip_flexion)"/>
        <Item name="link4" value="4" description="Link 4, moved by joint 4 (knee_flexion)"/>
        <Item name="link5" value="5" description="Link 5, moved by joint 5 (ankle_adduction)"/>
        <Item name="link6" value="6" description="Link 6, moved by joint 6 (ankle_flexion)"/>
        <Item name="link7" value="7" description="Link 7, moved by joint 7 (ankle_rotation)"/>
        <Item name="link8" value="8" description="Link 8, moved by joint 8 (toe_flexion)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SebsModel">
      <Enumeration>
        <Item name="lag" value="1" description="first-order lag of the SMA force"/>
        <Item name="phase_fraction" value="2" description="SMA wire with hysteresis (thermal model, Liang-Rogers phase fraction)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ParameterSet">
      <Enumeration>
        <Item name="anatomical" value="1" description="The shipped defaults: the paper&apos;s values and our sourced or placeholder values (fmu-leg/README.md)"/>
        <Item name="paper_fit" value="2" description="The band routing and the toe&apos;s stiffness fitted to the paper&apos;s outcomes (Fig. 8&apos;s steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: sebs.foot_anchor[3] = 0.09, sebs.full_length = 1.074496, sebs.shank_guide[1] = 0.25, sebs.shank_guide[2] = -0.08, sebs.thigh_guide[1] = 0.1, sebs.thigh_guide[2] = -0.09, sebs.waist_anchor[2] = 0.2, stiffness[8] = 15"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Scaling">
      <Enumeration>
        <Item name="explicit" value="1" description="The segments as their parameters give them (the Leg: dh_a, mass, com, inertia, Tables I and II)"/>
        <Item name="from_body" value="2" description="The segments from body_height and body_mass (de Leva 1996, Table 4, men), the devices&apos; attachment points with them"/>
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
    <ScalarVariable name="dh_alpha[1]" valueReference="0" description="Table I modified-DH twist alpha_(i-1) before joint 1 (hip_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="dh_alpha[2]" valueReference="1" description="Table I modified-DH twist alpha_(i-1) before joint 2 (hip_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="dh_alpha[3]" valueReference="2" description="Table I modified-DH twist alpha_(i-1) before joint 3 (hip_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="dh_alpha[4]" valueReference="3" description="Table I modified-DH twist alpha_(i-1) before joint 4 (knee_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="dh_alpha[5]" valueReference="4" description="Table I modified-DH twist alpha_(i-1) before joint 5 (ankle_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="dh_alpha[6]" valueReference="5" description="Table I modified-DH twist alpha_(i-1) before joint 6 (ankle_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="dh_alpha[7]" valueReference="6" description="Table I modified-DH twist alpha_(i-1) before joint 7 (ankle_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="dh_alpha[8]" valueReference="7" description="Table I modified-DH twist alpha_(i-1) before joint 8 (toe_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="dh_a[1]" valueReference="8" description="Table I modified-DH length a_(i-1) before joint 1 (hip_adduction); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="dh_a[2]" valueReference="9" description="Table I modified-DH length a_(i-1) before joint 2 (hip_rotation); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="dh_a[3]" valueReference="10" description="Table I modified-DH length a_(i-1) before joint 3 (hip_flexion); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="dh_a[4]" valueReference="11" description="Table I modified-DH length a_(i-1) before joint 4 (knee_flexion); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="3.93E-1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="dh_a[5]" valueReference="12" description="Table I modified-DH length a_(i-1) before joint 5 (ankle_adduction); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="3.63E-1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="dh_a[6]" valueReference="13" description="Table I modified-DH length a_(i-1) before joint 6 (ankle_flexion); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dh_a[7]" valueReference="14" description="Table I modified-DH length a_(i-1) before joint 7 (ankle_rotation); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="dh_a[8]" valueReference="15" description="Table I modified-DH length a_(i-1) before joint 8 (toe_flexion); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="-1.5E-1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="dh_theta[1]" valueReference="16" description="Table I modified-DH angle offset theta of joint 1 (hip_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="dh_theta[2]" valueReference="17" description="Table I modified-DH angle offset theta of joint 2 (hip_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="dh_theta[3]" valueReference="18" description="Table I modified-DH angle offset theta of joint 3 (hip_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="dh_theta[4]" valueReference="19" description="Table I modified-DH angle offset theta of joint 4 (knee_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="dh_theta[5]" valueReference="20" description="Table I modified-DH angle offset theta of joint 5 (ankle_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="dh_theta[6]" valueReference="21" description="Table I modified-DH angle offset theta of joint 6 (ankle_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.5707963267948966E0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="dh_theta[7]" valueReference="22" description="Table I modified-DH angle offset theta of joint 7 (ankle_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="dh_theta[8]" valueReference="23" description="Table I modified-DH angle offset theta of joint 8 (toe_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="dh_d[1]" valueReference="24" description="Table I modified-DH offset d of joint 1 (hip_adduction); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="dh_d[2]" valueReference="25" description="Table I modified-DH offset d of joint 2 (hip_rotation); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="dh_d[3]" valueReference="26" description="Table I modified-DH offset d of joint 3 (hip_flexion); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="dh_d[4]" valueReference="27" description="Table I modified-DH offset d of joint 4 (knee_flexion); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="dh_d[5]" valueReference="28" description="Table I modified-DH offset d of joint 5 (ankle_adduction); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="dh_d[6]" valueReference="29" description="Table I modified-DH offset d of joint 6 (ankle_flexion); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="dh_d[7]" valueReference="30" description="Table I modified-DH offset d of joint 7 (ankle_rotation); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="dh_d[8]" valueReference="31" description="Table I modified-DH offset d of joint 8 (toe_flexion); at most 1 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="mass[1]" valueReference="32" description="Mass of link 1 (moved by joint 1, hip_adduction); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="mass[2]" valueReference="33" description="Mass of link 2 (moved by joint 2, hip_rotation); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="mass[3]" valueReference="34" description="Mass of link 3 (moved by joint 3, hip_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="1.034E1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="mass[4]" valueReference="35" description="Mass of link 4 (moved by joint 4, knee_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="4.04E0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="mass[5]" valueReference="36" description="Mass of link 5 (moved by joint 5, ankle_adduction); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="mass[6]" valueReference="37" description="Mass of link 6 (moved by joint 6, ankle_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="mass[7]" valueReference="38" description="Mass of link 7 (moved by joint 7, ankle_rotation); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="1.01E0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="mass[8]" valueReference="39" description="Mass of link 8 (moved by joint 8, toe_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" max="50.0" start="2.166E-1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="com[1,1]" valueReference="40" description="Centre of gravity of link 1, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="com[1,2]" valueReference="41" description="Centre of gravity of link 1, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="com[1,3]" valueReference="42" description="Centre of gravity of link 1, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="com[2,1]" valueReference="43" description="Centre of gravity of link 2, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="com[2,2]" valueReference="44" description="Centre of gravity of link 2, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="com[2,3]" valueReference="45" description="Centre of gravity of link 2, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="com[3,1]" valueReference="46" description="Centre of gravity of link 3, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="1.815E-1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="com[3,2]" valueReference="47" description="Centre of gravity of link 3, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="com[3,3]" valueReference="48" description="Centre of gravity of link 3, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="com[4,1]" valueReference="49" description="Centre of gravity of link 4, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="1.675E-1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="com[4,2]" valueReference="50" description="Centre of gravity of link 4, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="com[4,3]" valueReference="51" description="Centre of gravity of link 4, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="com[5,1]" valueReference="52" description="Centre of gravity of link 5, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="com[5,2]" valueReference="53" description="Centre of gravity of link 5, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="com[5,3]" valueReference="54" description="Centre of gravity of link 5, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="com[6,1]" valueReference="55" description="Centre of gravity of link 6, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="com[6,2]" valueReference="56" description="Centre of gravity of link 6, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="com[6,3]" valueReference="57" description="Centre of gravity of link 6, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="com[7,1]" valueReference="58" description="Centre of gravity of link 7, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="-7E-2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="com[7,2]" valueReference="59" description="Centre of gravity of link 7, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="com[7,3]" valueReference="60" description="Centre of gravity of link 7, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="com[8,1]" valueReference="61" description="Centre of gravity of link 8, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="-3.46E-2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="com[8,2]" valueReference="62" description="Centre of gravity of link 8, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="com[8,3]" valueReference="63" description="Centre of gravity of link 8, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="inertia[1,1]" valueReference="64" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="inertia[1,2]" valueReference="65" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="inertia[1,3]" valueReference="66" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="inertia[2,1]" valueReference="67" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="inertia[2,2]" valueReference="68" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="inertia[2,3]" valueReference="69" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="inertia[3,1]" valueReference="70" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="4.646E-2"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="inertia[3,2]" valueReference="71" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="1.6898E-1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="inertia[3,3]" valueReference="72" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="1.7809E-1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="inertia[4,1]" valueReference="73" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="7.2E-3"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="inertia[4,2]" valueReference="74" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="6.181E-2"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="inertia[4,3]" valueReference="75" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="6.271E-2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="inertia[5,1]" valueReference="76" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="inertia[5,2]" valueReference="77" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="inertia[5,3]" valueReference="78" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="inertia[6,1]" valueReference="79" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="inertia[6,2]" valueReference="80" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="inertia[6,3]" valueReference="81" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="inertia[7,1]" valueReference="82" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="8.7E-4"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="inertia[7,2]" valueReference="83" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="4.71E-3"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="inertia[7,3]" valueReference="84" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="4.88E-3"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="inertia[8,1]" valueReference="85" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="1E-4"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="inertia[8,2]" valueReference="86" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="2E-4"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="inertia[8,3]" valueReference="87" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="1E-4"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="gravity[1]" valueReference="88" description="Gravity, x in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="gravity[2]" valueReference="89" description="Gravity, y in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="gravity[3]" valueReference="90" description="Gravity, z in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="stiffness[1]" valueReference="91" description="Passive stiffness of joint 1 (hip_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="stiffness[2]" valueReference="92" description="Passive stiffness of joint 2 (hip_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="stiffness[3]" valueReference="93" description="Passive stiffness of joint 3 (hip_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="stiffness[4]" valueReference="94" description="Passive stiffness of joint 4 (knee_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="9.5E0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="stiffness[5]" valueReference="95" description="Passive stiffness of joint 5 (ankle_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="11.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="stiffness[6]" valueReference="96" description="Passive stiffness of joint 6 (ankle_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="stiffness[7]" valueReference="97" description="Passive stiffness of joint 7 (ankle_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="stiffness[8]" valueReference="98" description="Passive stiffness of joint 8 (toe_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="damping_ratio[1]" valueReference="99" description="Passive damping of joint 1 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="damping_ratio[2]" valueReference="100" description="Passive damping of joint 2 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="damping_ratio[3]" valueReference="101" description="Passive damping of joint 3 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="damping_ratio[4]" valueReference="102" description="Passive damping of joint 4 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="damping_ratio[5]" valueReference="103" description="Passive damping of joint 5 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="damping_ratio[6]" valueReference="104" description="Passive damping of joint 6 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="damping_ratio[7]" valueReference="105" description="Passive damping of joint 7 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="damping_ratio[8]" valueReference="106" description="Passive damping of joint 8 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="q_relaxed[1]" valueReference="107" description="Relaxed pose: rest angle of joint 1&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.235987755982988E-1" max="7.853981633974483E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="q_relaxed[2]" valueReference="108" description="Relaxed pose: rest angle of joint 2&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.853981633974483E-1" max="6.108652381980153E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="q_relaxed[3]" valueReference="109" description="Relaxed pose: rest angle of joint 3&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.490658503988659E-1" max="2.0943951023931953E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="q_relaxed[4]" valueReference="110" description="Relaxed pose: rest angle of joint 4&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.443460952792061E0" max="3.490658503988659E-2" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="q_relaxed[5]" valueReference="111" description="Relaxed pose: rest angle of joint 5&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.7453292519943295E-1" max="2.617993877991494E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="q_relaxed[6]" valueReference="112" description="Relaxed pose: rest angle of joint 6&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.108652381980153E-1" max="3.490658503988659E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="q_relaxed[7]" valueReference="113" description="Relaxed pose: rest angle of joint 7&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.490658503988659E-1" max="1.7453292519943295E-1" start="-3.141592653589793E-1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="q_relaxed[8]" valueReference="114" description="Relaxed pose: rest angle of joint 8&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.235987755982988E-1" max="5.235987755982988E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="q_start[1]" valueReference="115" description="Initial angle of joint 1 (hip_adduction), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.235987755982988E-1" max="7.853981633974483E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="q_start[2]" valueReference="116" description="Initial angle of joint 2 (hip_rotation), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-7.853981633974483E-1" max="6.108652381980153E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="q_start[3]" valueReference="117" description="Initial angle of joint 3 (hip_flexion), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.490658503988659E-1" max="2.0943951023931953E0" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="q_start[4]" valueReference="118" description="Initial angle of joint 4 (knee_flexion), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-2.443460952792061E0" max="3.490658503988659E-2" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="q_start[5]" valueReference="119" description="Initial angle of joint 5 (ankle_adduction), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.7453292519943295E-1" max="2.617993877991494E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="q_start[6]" valueReference="120" description="Initial angle of joint 6 (ankle_flexion), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-6.108652381980153E-1" max="3.490658503988659E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="q_start[7]" valueReference="121" description="Initial angle of joint 7 (ankle_rotation), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.490658503988659E-1" max="1.7453292519943295E-1" start="-3.141592653589793E-1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="q_start[8]" valueReference="122" description="Initial angle of joint 8 (toe_flexion), within its range of motion (Table II)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-5.235987755982988E-1" max="5.235987755982988E-1" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="qd_start[1]" valueReference="123" description="Initial velocity of joint 1 (hip_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="qd_start[2]" valueReference="124" description="Initial velocity of joint 2 (hip_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="qd_start[3]" valueReference="125" description="Initial velocity of joint 3 (hip_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="qd_start[4]" valueReference="126" description="Initial velocity of joint 4 (knee_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="qd_start[5]" valueReference="127" description="Initial velocity of joint 5 (ankle_adduction)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="qd_start[6]" valueReference="128" description="Initial velocity of joint 6 (ankle_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="qd_start[7]" valueReference="129" description="Initial velocity of joint 7 (ankle_rotation)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="qd_start[8]" valueReference="130" description="Initial velocity of joint 8 (toe_flexion)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="q_lower[1]" valueReference="131" description="Lower range-of-motion limit of joint 1 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.235987755982988E-1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="q_lower[2]" valueReference="132" description="Lower range-of-motion limit of joint 2 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-7.853981633974483E-1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="q_lower[3]" valueReference="133" description="Lower range-of-motion limit of joint 3 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.490658503988659E-1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="q_lower[4]" valueReference="134" description="Lower range-of-motion limit of joint 4 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.443460952792061E0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="q_lower[5]" valueReference="135" description="Lower range-of-motion limit of joint 5 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.7453292519943295E-1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="q_lower[6]" valueReference="136" description="Lower range-of-motion limit of joint 6 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.108652381980153E-1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="q_lower[7]" valueReference="137" description="Lower range-of-motion limit of joint 7 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-3.490658503988659E-1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="q_lower[8]" valueReference="138" description="Lower range-of-motion limit of joint 8 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.235987755982988E-1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="q_upper[1]" valueReference="139" description="Upper range-of-motion limit of joint 1 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="7.853981633974483E-1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="q_upper[2]" valueReference="140" description="Upper range-of-motion limit of joint 2 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="6.108652381980153E-1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="q_upper[3]" valueReference="141" description="Upper range-of-motion limit of joint 3 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.0943951023931953E0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="q_upper[4]" valueReference="142" description="Upper range-of-motion limit of joint 4 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.490658503988659E-2"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="q_upper[5]" valueReference="143" description="Upper range-of-motion limit of joint 5 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.617993877991494E-1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="q_upper[6]" valueReference="144" description="Upper range-of-motion limit of joint 6 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.490658503988659E-1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="q_upper[7]" valueReference="145" description="Upper range-of-motion limit of joint 7 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.7453292519943295E-1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="q_upper[8]" valueReference="146" description="Upper range-of-motion limit of joint 8 (wall)" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="5.235987755982988E-1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wall_stiffness[1]" valueReference="147" description="Stiffness of joint 1&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wall_stiffness[2]" valueReference="148" description="Stiffness of joint 2&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wall_stiffness[3]" valueReference="149" description="Stiffness of joint 3&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wall_stiffness[4]" valueReference="150" description="Stiffness of joint 4&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wall_stiffness[5]" valueReference="151" description="Stiffness of joint 5&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wall_stiffness[6]" valueReference="152" description="Stiffness of joint 6&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wall_stiffness[7]" valueReference="153" description="Stiffness of joint 7&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wall_stiffness[8]" valueReference="154" description="Stiffness of joint 8&apos;s limit walls" causality="parameter" variability="fixed">
      <Real declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="break_torque[1]" valueReference="155" description="Maximum torque of joint 1: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="break_torque[2]" valueReference="156" description="Maximum torque of joint 2: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="break_torque[3]" valueReference="157" description="Maximum torque of joint 3: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="break_torque[4]" valueReference="158" description="Maximum torque of joint 4: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="134.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="break_torque[5]" valueReference="159" description="Maximum torque of joint 5: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="3.41E1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="break_torque[6]" valueReference="160" description="Maximum torque of joint 6: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="3.31E1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="break_torque[7]" valueReference="161" description="Maximum torque of joint 7: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="6.95E1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="break_torque[8]" valueReference="162" description="Maximum torque of joint 8: its wall breaks above it" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="max_step" valueReference="163" description="Largest internal step: solver 1 splits a communication step into equal RK4 steps of at most this; solver 2 never steps further" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-6" max="1E-1" start="1E-3"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="solver" valueReference="0" description="Integrator inside doStep: rk4 (1), classical RK4 on a fixed grid of max_step (constant cost, for real time); dormand_prince (2), adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks (robust when broken joints let the leg reach stiff poses)" causality="parameter" variability="fixed">
      <Enumeration declaredType="Solver" min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="solver_tolerance" valueReference="164" description="Relative error tolerance of solver 2 per step; the absolute tolerance is 1 % of it (in rad, rad/s, N, N.m)" causality="parameter" variability="fixed">
      <Real min="1E-12" max="1E-3" start="1E-8"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="sebs.waist_anchor[1]" valueReference="165" description="Elastic band&apos;s waist anchor, x in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="sebs.waist_anchor[2]" valueReference="166" description="Elastic band&apos;s waist anchor, y in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="sebs.waist_anchor[3]" valueReference="167" description="Elastic band&apos;s waist anchor, z in the hip base frame" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="sebs.foot_anchor[1]" valueReference="168" description="Elastic band&apos;s foot anchor, x in the frame of link sebs.foot_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="sebs.foot_anchor[2]" valueReference="169" description="Elastic band&apos;s foot anchor, y in the frame of link sebs.foot_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="sebs.foot_anchor[3]" valueReference="170" description="Elastic band&apos;s foot anchor, z in the frame of link sebs.foot_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="6E-2"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="sebs.thigh_guide[1]" valueReference="171" description="Elastic band&apos;s guide behind the knee on the thigh, x in the frame of link 3" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="2E-1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="sebs.thigh_guide[2]" valueReference="172" description="Elastic band&apos;s guide behind the knee on the thigh, y in the frame of link 3" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="-6E-2"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="sebs.thigh_guide[3]" valueReference="173" description="Elastic band&apos;s guide behind the knee on the thigh, z in the frame of link 3" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="sebs.shank_guide[1]" valueReference="174" description="Elastic band&apos;s guide behind the knee on the shank, x in the frame of link 4" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="1.5E-1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="sebs.shank_guide[2]" valueReference="175" description="Elastic band&apos;s guide behind the knee on the shank, y in the frame of link 4" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="-5E-2"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="sebs.shank_guide[3]" valueReference="176" description="Elastic band&apos;s guide behind the knee on the shank, z in the frame of link 4" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="sebs.rest_length" valueReference="177" description="Elastic band path length waist - guides - foot below which the band is slack" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="5.0" start="5E-1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="sebs.full_length" valueReference="178" description="Elastic band path length at full leg extension (commanded force reached)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-3" max="5.0" start="9.26628E-1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="sebs.heating_time" valueReference="179" description="SMA lag time constant while the band force rises (heating; sebs.model 1)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-4" max="1000.0" start="5E-1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="sebs.cooling_time" valueReference="180" description="SMA lag time constant while the band force falls (cooling; sebs.model 1)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-4" max="1000.0" start="4.8E0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="sebs.max_force" valueReference="181" description="Largest band force the SMA actuators produce (sebs.model 2: the force of fully austenitic wires)" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="alas.heating_time" valueReference="182" description="ALAS SMA time constant while its torque magnitude rises (heating)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-4" max="1000.0" start="5E-1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="alas.cooling_time" valueReference="183" description="ALAS SMA time constant while its torque falls (cooling)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-4" max="1000.0" start="4.8E0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="alas.max_torque" valueReference="184" description="Largest ALAS torque magnitude" causality="parameter" variability="fixed">
      <Real declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="eapb.thigh_anchor[1]" valueReference="185" description="EAP band&apos;s proximal anchor, x in the frame of link eapb.thigh_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="2E-1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="eapb.thigh_anchor[2]" valueReference="186" description="EAP band&apos;s proximal anchor, y in the frame of link eapb.thigh_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="-6E-2"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="eapb.thigh_anchor[3]" valueReference="187" description="EAP band&apos;s proximal anchor, z in the frame of link eapb.thigh_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="eapb.shank_anchor[1]" valueReference="188" description="EAP band&apos;s distal anchor, x in the frame of link eapb.shank_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="1.5E-1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="eapb.shank_anchor[2]" valueReference="189" description="EAP band&apos;s distal anchor, y in the frame of link eapb.shank_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="-5E-2"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="eapb.shank_anchor[3]" valueReference="190" description="EAP band&apos;s distal anchor, z in the frame of link eapb.shank_link" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="eapb.stiffness" valueReference="191" description="Stiffness of the dielectric-elastomer band: tension k (L - rest_length) at 0 V" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="1000000.0" start="500.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="eapb.rest_length" valueReference="192" description="Rest length of the dielectric-elastomer band (slack below it at 0 V)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" max="5.0" start="3.432E-1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="eapb.gain" valueReference="193" description="Electrostatic (Maxwell) force per squared voltage, F_M = gain V^2 = n eps0 eps_r w V^2 / z; it lowers the band&apos;s tension" causality="parameter" variability="fixed">
      <Real unit="N/V2" min="1E-15" max="1.0" start="2E-6"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="eapb.time_constant" valueReference="194" description="Time constant of the electrostatic force&apos;s first-order lag" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="1E-5" max="100.0" start="5E-2"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="eapb.max_voltage" valueReference="195" description="EAP voltage saturation" causality="parameter" variability="fixed">
      <Real declaredType="Voltage" unit="V" min="1E-3" max="1000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="tau_human[1]" valueReference="196" description="Human torque at joint 1 (hip_adduction)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="tau_human[2]" valueReference="197" description="Human torque at joint 2 (hip_rotation)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="tau_human[3]" valueReference="198" description="Human torque at joint 3 (hip_flexion)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="tau_human[4]" valueReference="199" description="Human torque at joint 4 (knee_flexion)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="tau_human[5]" valueReference="200" description="Human torque at joint 5 (ankle_adduction)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="tau_human[6]" valueReference="201" description="Human torque at joint 6 (ankle_flexion)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="tau_human[7]" valueReference="202" description="Human torque at joint 7 (ankle_rotation)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="tau_human[8]" valueReference="203" description="Human torque at joint 8 (toe_flexion)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="band_force_command" valueReference="204" description="Commanded elastic-band force (from the CCU)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="alas_command" valueReference="205" description="Commanded ALAS torque on the ankle ab/adduction" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="eapb_voltage" valueReference="206" description="EAP band voltage" causality="input" variability="continuous">
      <Real declaredType="Voltage" unit="V" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="f_ext[1]" valueReference="207" description="External force on link f_ext_link, x in the hip base frame" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="f_ext[2]" valueReference="208" description="External force on link f_ext_link, y in the hip base frame" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="f_ext[3]" valueReference="209" description="External force on link f_ext_link, z in the hip base frame" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="f_ext_point[1]" valueReference="210" description="Attack point of the external force, x in the frame of link f_ext_link" causality="input" variability="continuous">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="f_ext_point[2]" valueReference="211" description="Attack point of the external force, y in the frame of link f_ext_link" causality="input" variability="continuous">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="f_ext_point[3]" valueReference="212" description="Attack point of the external force, z in the frame of link f_ext_link" causality="input" variability="continuous">
      <Real declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="q[1]" valueReference="213" description="Angle of joint 1 (hip_adduction)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="q[2]" valueReference="214" description="Angle of joint 2 (hip_rotation)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="q[3]" valueReference="215" description="Angle of joint 3 (hip_flexion)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="q[4]" valueReference="216" description="Angle of joint 4 (knee_flexion)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="q[5]" valueReference="217" description="Angle of joint 5 (ankle_adduction)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="q[6]" valueReference="218" description="Angle of joint 6 (ankle_flexion)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="q[7]" valueReference="219" description="Angle of joint 7 (ankle_rotation)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="q[8]" valueReference="220" description="Angle of joint 8 (toe_flexion)" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="qd[1]" valueReference="221" description="Velocity of joint 1 (hip_adduction)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="215"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="qd[2]" valueReference="222" description="Velocity of joint 2 (hip_rotation)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="216"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="qd[3]" valueReference="223" description="Velocity of joint 3 (hip_flexion)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="217"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="qd[4]" valueReference="224" description="Velocity of joint 4 (knee_flexion)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="218"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="qd[5]" valueReference="225" description="Velocity of joint 5 (ankle_adduction)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="219"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="qd[6]" valueReference="226" description="Velocity of joint 6 (ankle_flexion)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="220"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="qd[7]" valueReference="227" description="Velocity of joint 7 (ankle_rotation)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="221"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="qd[8]" valueReference="228" description="Velocity of joint 8 (toe_flexion)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" derivative="222"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="tau_device[1]" valueReference="229" description="Device torque (SEBS + ALAS + EAPB) at joint 1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="tau_device[2]" valueReference="230" description="Device torque (SEBS + ALAS + EAPB) at joint 2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="tau_device[3]" valueReference="231" description="Device torque (SEBS + ALAS + EAPB) at joint 3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="tau_device[4]" valueReference="232" description="Device torque (SEBS + ALAS + EAPB) at joint 4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="tau_device[5]" valueReference="233" description="Device torque (SEBS + ALAS + EAPB) at joint 5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="tau_device[6]" valueReference="234" description="Device torque (SEBS + ALAS + EAPB) at joint 6" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="tau_device[7]" valueReference="235" description="Device torque (SEBS + ALAS + EAPB) at joint 7" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="tau_device[8]" valueReference="236" description="Device torque (SEBS + ALAS + EAPB) at joint 8" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="tau_passive[1]" valueReference="237" description="Passive spring-damper torque at joint 1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="tau_passive[2]" valueReference="238" description="Passive spring-damper torque at joint 2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="tau_passive[3]" valueReference="239" description="Passive spring-damper torque at joint 3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="tau_passive[4]" valueReference="240" description="Passive spring-damper torque at joint 4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="tau_passive[5]" valueReference="241" description="Passive spring-damper torque at joint 5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="tau_passive[6]" valueReference="242" description="Passive spring-damper torque at joint 6" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="tau_passive[7]" valueReference="243" description="Passive spring-damper torque at joint 7" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="tau_passive[8]" valueReference="244" description="Passive spring-damper torque at joint 8" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="tau_wall[1]" valueReference="245" description="Limit-wall torque at joint 1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="tau_wall[2]" valueReference="246" description="Limit-wall torque at joint 2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="tau_wall[3]" valueReference="247" description="Limit-wall torque at joint 3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="tau_wall[4]" valueReference="248" description="Limit-wall torque at joint 4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="tau_wall[5]" valueReference="249" description="Limit-wall torque at joint 5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="tau_wall[6]" valueReference="250" description="Limit-wall torque at joint 6" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="tau_wall[7]" valueReference="251" description="Limit-wall torque at joint 7" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="tau_wall[8]" valueReference="252" description="Limit-wall torque at joint 8" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="tau_wall_elastic[1]" valueReference="253" description="Elastic part -K x of the limit-wall torque at joint 1: the wall breaks when its magnitude exceeds break_torque[1]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="tau_wall_elastic[2]" valueReference="254" description="Elastic part -K x of the limit-wall torque at joint 2: the wall breaks when its magnitude exceeds break_torque[2]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="tau_wall_elastic[3]" valueReference="255" description="Elastic part -K x of the limit-wall torque at joint 3: the wall breaks when its magnitude exceeds break_torque[3]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="tau_wall_elastic[4]" valueReference="256" description="Elastic part -K x of the limit-wall torque at joint 4: the wall breaks when its magnitude exceeds break_torque[4]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="tau_wall_elastic[5]" valueReference="257" description="Elastic part -K x of the limit-wall torque at joint 5: the wall breaks when its magnitude exceeds break_torque[5]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="tau_wall_elastic[6]" valueReference="258" description="Elastic part -K x of the limit-wall torque at joint 6: the wall breaks when its magnitude exceeds break_torque[6]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="tau_wall_elastic[7]" valueReference="259" description="Elastic part -K x of the limit-wall torque at joint 7: the wall breaks when its magnitude exceeds break_torque[7]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="tau_wall_elastic[8]" valueReference="260" description="Elastic part -K x of the limit-wall torque at joint 8: the wall breaks when its magnitude exceeds break_torque[8]" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="tau_ext[1]" valueReference="261" description="Torque of the external force at joint 1" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="tau_ext[2]" valueReference="262" description="Torque of the external force at joint 2" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="tau_ext[3]" valueReference="263" description="Torque of the external force at joint 3" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="tau_ext[4]" valueReference="264" description="Torque of the external force at joint 4" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="tau_ext[5]" valueReference="265" description="Torque of the external force at joint 5" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="tau_ext[6]" valueReference="266" description="Torque of the external force at joint 6" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="tau_ext[7]" valueReference="267" description="Torque of the external force at joint 7" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="tau_ext[8]" valueReference="268" description="Torque of the external force at joint 8" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="damping[1]" valueReference="269" description="Passive damping of joint 1, damping_ratio[1] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="damping[2]" valueReference="270" description="Passive damping of joint 2, damping_ratio[2] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="damping[3]" valueReference="271" description="Passive damping of joint 3, damping_ratio[3] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="damping[4]" valueReference="272" description="Passive damping of joint 4, damping_ratio[4] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="damping[5]" valueReference="273" description="Passive damping of joint 5, damping_ratio[5] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="damping[6]" valueReference="274" description="Passive damping of joint 6, damping_ratio[6] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="damping[7]" valueReference="275" description="Passive damping of joint 7, damping_ratio[7] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="damping[8]" valueReference="276" description="Passive damping of joint 8, damping_ratio[8] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="band_length" valueReference="277" description="Elastic band length, waist anchor to foot anchor" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="band_extension" valueReference="278" description="Band extension (L - rest_length) / (full_length - rest_length), in [0, 1]" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="band_force" valueReference="279" description="Elastic band tension force" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="sma_force" valueReference="280" description="SMA actuator force of the band: the band force at full extension" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="alas_torque" valueReference="281" description="ALAS SMA actuator state: torque on the ankle ab/adduction" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="eapb_force" valueReference="282" description="Tension of the EAP band, max(0, stiffness (L - rest_length) - eapb_electrostatic_force)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="eapb_electrostatic_force" valueReference="283" description="EAP actuator state: electrostatic (Maxwell) force by which the voltage lowers the band&apos;s tension" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="origin[1,1]" valueReference="284" description="Origin of joint frame 1, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="origin[1,2]" valueReference="285" description="Origin of joint frame 1, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="origin[1,3]" valueReference="286" description="Origin of joint frame 1, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="origin[2,1]" valueReference="287" description="Origin of joint frame 2, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="origin[2,2]" valueReference="288" description="Origin of joint frame 2, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="origin[2,3]" valueReference="289" description="Origin of joint frame 2, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="origin[3,1]" valueReference="290" description="Origin of joint frame 3, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="origin[3,2]" valueReference="291" description="Origin of joint frame 3, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="origin[3,3]" valueReference="292" description="Origin of joint frame 3, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="origin[4,1]" valueReference="293" description="Origin of joint frame 4, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="origin[4,2]" valueReference="294" description="Origin of joint frame 4, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="origin[4,3]" valueReference="295" description="Origin of joint frame 4, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="origin[5,1]" valueReference="296" description="Origin of joint frame 5, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="origin[5,2]" valueReference="297" description="Origin of joint frame 5, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="origin[5,3]" valueReference="298" description="Origin of joint frame 5, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="origin[6,1]" valueReference="299" description="Origin of joint frame 6, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="origin[6,2]" valueReference="300" description="Origin of joint frame 6, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="origin[6,3]" valueReference="301" description="Origin of joint frame 6, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="origin[7,1]" valueReference="302" description="Origin of joint frame 7, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="origin[7,2]" valueReference="303" description="Origin of joint frame 7, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="origin[7,3]" valueReference="304" description="Origin of joint frame 7, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="origin[8,1]" valueReference="305" description="Origin of joint frame 8, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="origin[8,2]" valueReference="306" description="Origin of joint frame 8, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="origin[8,3]" valueReference="307" description="Origin of joint frame 8, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="orientation[1,1]" valueReference="308" description="Orientation of link frame 1 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="orientation[1,2]" valueReference="309" description="Orientation of link frame 1 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="orientation[1,3]" valueReference="310" description="Orientation of link frame 1 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="orientation[1,4]" valueReference="311" description="Orientation of link frame 1 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="orientation[2,1]" valueReference="312" description="Orientation of link frame 2 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="orientation[2,2]" valueReference="313" description="Orientation of link frame 2 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="orientation[2,3]" valueReference="314" description="Orientation of link frame 2 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="orientation[2,4]" valueReference="315" description="Orientation of link frame 2 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="orientation[3,1]" valueReference="316" description="Orientation of link frame 3 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="orientation[3,2]" valueReference="317" description="Orientation of link frame 3 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="orientation[3,3]" valueReference="318" description="Orientation of link frame 3 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="orientation[3,4]" valueReference="319" description="Orientation of link frame 3 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="orientation[4,1]" valueReference="320" description="Orientation of link frame 4 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="orientation[4,2]" valueReference="321" description="Orientation of link frame 4 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="orientation[4,3]" valueReference="322" description="Orientation of link frame 4 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="orientation[4,4]" valueReference="323" description="Orientation of link frame 4 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="orientation[5,1]" valueReference="324" description="Orientation of link frame 5 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="orientation[5,2]" valueReference="325" description="Orientation of link frame 5 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="orientation[5,3]" valueReference="326" description="Orientation of link frame 5 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="orientation[5,4]" valueReference="327" description="Orientation of link frame 5 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="orientation[6,1]" valueReference="328" description="Orientation of link frame 6 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="orientation[6,2]" valueReference="329" description="Orientation of link frame 6 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="orientation[6,3]" valueReference="330" description="Orientation of link frame 6 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="orientation[6,4]" valueReference="331" description="Orientation of link frame 6 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="orientation[7,1]" valueReference="332" description="Orientation of link frame 7 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="orientation[7,2]" valueReference="333" description="Orientation of link frame 7 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="orientation[7,3]" valueReference="334" description="Orientation of link frame 7 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="orientation[7,4]" valueReference="335" description="Orientation of link frame 7 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="orientation[8,1]" valueReference="336" description="Orientation of link frame 8 in the hip base frame, unit quaternion w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="orientation[8,2]" valueReference="337" description="Orientation of link frame 8 in the hip base frame, unit quaternion x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="orientation[8,3]" valueReference="338" description="Orientation of link frame 8 in the hip base frame, unit quaternion y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="orientation[8,4]" valueReference="339" description="Orientation of link frame 8 in the hip base frame, unit quaternion z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="sebs_waist[1]" valueReference="340" description="Elastic band waist attachment point, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="sebs_waist[2]" valueReference="341" description="Elastic band waist attachment point, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="sebs_waist[3]" valueReference="342" description="Elastic band waist attachment point, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="sebs_foot[1]" valueReference="343" description="Elastic band foot attachment point, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="sebs_foot[2]" valueReference="344" description="Elastic band foot attachment point, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="sebs_foot[3]" valueReference="345" description="Elastic band foot attachment point, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="sebs_thigh[1]" valueReference="346" description="Elastic band&apos;s thigh guide, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="sebs_thigh[2]" valueReference="347" description="Elastic band&apos;s thigh guide, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="sebs_thigh[3]" valueReference="348" description="Elastic band&apos;s thigh guide, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="sebs_shank[1]" valueReference="349" description="Elastic band&apos;s shank guide, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="sebs_shank[2]" valueReference="350" description="Elastic band&apos;s shank guide, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="sebs_shank[3]" valueReference="351" description="Elastic band&apos;s shank guide, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="eapb_thigh[1]" valueReference="352" description="EAP band proximal attachment point, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="eapb_thigh[2]" valueReference="353" description="EAP band proximal attachment point, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="eapb_thigh[3]" valueReference="354" description="EAP band proximal attachment point, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="eapb_shank[1]" valueReference="355" description="EAP band distal attachment point, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="eapb_shank[2]" valueReference="356" description="EAP band distal attachment point, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="eapb_shank[3]" valueReference="357" description="EAP band distal attachment point, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="f_ext_position[1]" valueReference="358" description="Attack point of the external force, x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="f_ext_position[2]" valueReference="359" description="Attack point of the external force, y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="f_ext_position[3]" valueReference="360" description="Attack point of the external force, z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="E_kin" valueReference="361" description="Kinetic energy of the leg, 1/2 qd^T M(q) qd" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="E_pot" valueReference="362" description="Potential energy: gravity (zero at the hip) + joint springs + wall springs + the EAP band&apos;s elastic energy" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="sebs.foot_link" valueReference="1" description="Link carrying the band&apos;s foot anchor; distal of the shank (links 5 to 8)" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegLink" min="1" max="8" start="7"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="alas.joint" valueReference="2" description="Joint the ALAS torque acts on (ankle ab/adduction)" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegJoint" min="1" max="8" start="5"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="eapb.thigh_link" valueReference="3" description="Link carrying the EAP band&apos;s proximal anchor" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegLink" min="1" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="eapb.shank_link" valueReference="4" description="Link carrying the EAP band&apos;s distal anchor" causality="parameter" variability="fixed">
      <Enumeration declaredType="LegLink" min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="f_ext_link" valueReference="5" description="Link the external force acts on; none (0): no external force" causality="input" variability="discrete">
      <Enumeration declaredType="ForceLink" min="0" max="8" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="limits_enabled" valueReference="0" description="Range-of-motion walls active (false: no walls, nothing breaks)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="limit_active[1]" valueReference="1" description="Joint 1 (hip_adduction) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="limit_active[2]" valueReference="2" description="Joint 2 (hip_rotation) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="limit_active[3]" valueReference="3" description="Joint 3 (hip_flexion) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="limit_active[4]" valueReference="4" description="Joint 4 (knee_flexion) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="limit_active[5]" valueReference="5" description="Joint 5 (ankle_adduction) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="limit_active[6]" valueReference="6" description="Joint 6 (ankle_flexion) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="limit_active[7]" valueReference="7" description="Joint 7 (ankle_rotation) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="limit_active[8]" valueReference="8" description="Joint 8 (toe_flexion) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="broken[1]" valueReference="9" description="Joint 1 (hip_adduction) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="broken[2]" valueReference="10" description="Joint 2 (hip_rotation) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="broken[3]" valueReference="11" description="Joint 3 (hip_flexion) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="broken[4]" valueReference="12" description="Joint 4 (knee_flexion) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="broken[5]" valueReference="13" description="Joint 5 (ankle_adduction) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="broken[6]" valueReference="14" description="Joint 6 (ankle_flexion) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="broken[7]" valueReference="15" description="Joint 7 (ankle_rotation) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="broken[8]" valueReference="16" description="Joint 8 (toe_flexion) is broken (its wall gave way)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="sebs.wire_diameter" valueReference="363" description="SMA wire diameter d (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-5" max="1E-2" start="2.5E-4"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="sebs.density" valueReference="364" description="SMA wire density (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="6450.0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="sebs.specific_heat" valueReference="365" description="SMA wire specific heat (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="J/(kg.K)" min="1.0" max="100000.0" start="837.0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="sebs.latent_heat" valueReference="366" description="Latent heat of the SMA transformation (0: none) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="J/kg" min="0.0" max="10000000.0" start="24200.0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="sebs.resistivity" valueReference="367" description="SMA wire electrical resistivity (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="Ohm.m" min="1E-9" max="1E-3" start="9E-7"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="sebs.heat_transfer" valueReference="368" description="Convective heat transfer coefficient at the SMA wire&apos;s surface (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="W/(m2.K)" min="1E-3" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="sebs.ambient_temperature" valueReference="369" description="Ambient temperature of the SMA wires (also their start temperature) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="1000.0" start="2.9315E2"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="sebs.martensite_finish" valueReference="370" description="SMA martensite finish temperature Mf (at the rated stress) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.1515E2"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="sebs.martensite_start" valueReference="371" description="SMA martensite start temperature Ms (at the rated stress; Mf &lt; Ms &lt; As) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.2515E2"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="sebs.austenite_start" valueReference="372" description="SMA austenite start temperature As (at the rated stress; Ms &lt; As &lt; Af) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.4115E2"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="sebs.austenite_finish" valueReference="373" description="SMA austenite finish temperature Af (at the rated stress) (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.5115E2"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="sebs.max_current" valueReference="374" description="SMA driver current limit per wire (sebs.model 2)" causality="parameter" variability="fixed">
      <Real unit="A" min="1E-6" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="sebs.force_band" valueReference="375" description="SMA driver: force error below the command at which it heats with its full current (sebs.model 2)" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="1E-6" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="sma_temperature" valueReference="376" description="SEBS SMA wire temperature (sebs.model 1: sebs.ambient_temperature)" causality="output" variability="continuous">
      <Real declaredType="Temperature" unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="sma_martensite_fraction" valueReference="377" description="SEBS SMA wire martensite fraction xi, austenite 1 - xi; sma_force = sebs.max_force (1 - xi) (sebs.model 1: the fraction that force implies)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="sma_heating_power" valueReference="378" description="SEBS SMA driver&apos;s heating power per metre of wire (sebs.model 1: 0)" causality="output" variability="continuous">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="sebs.model" valueReference="6" description="SEBS actuator model: lag (1), first-order lag of the force (sebs.heating_time, sebs.cooling_time); phase_fraction (2), SMA wire with hysteresis: lumped thermal model, Liang-Rogers phase fraction, force = sebs.max_force times the austenite fraction, current-limited force-loop driver" causality="parameter" variability="fixed">
      <Enumeration declaredType="SebsModel" min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="der(qd[1])" valueReference="379" description="Acceleration of joint 1 (hip_adduction) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="223"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="der(qd[2])" valueReference="380" description="Acceleration of joint 2 (hip_rotation) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="224"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="der(qd[3])" valueReference="381" description="Acceleration of joint 3 (hip_flexion) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="225"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="der(qd[4])" valueReference="382" description="Acceleration of joint 4 (knee_flexion) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="226"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="der(qd[5])" valueReference="383" description="Acceleration of joint 5 (ankle_adduction) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="227"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="der(qd[6])" valueReference="384" description="Acceleration of joint 6 (ankle_flexion) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="228"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="der(qd[7])" valueReference="385" description="Acceleration of joint 7 (ankle_rotation) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="229"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="der(qd[8])" valueReference="386" description="Acceleration of joint 8 (toe_flexion) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="230"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="sebs_actuator_state" valueReference="387" description="SEBS actuator state: the band&apos;s SMA force F_sma in N (sebs.model 1, lag) or the SMA wire temperature in K (sebs.model 2, phase fraction)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="der(sebs_actuator_state)" valueReference="388" description="Rate of the SEBS actuator state (N/s for sebs.model 1, K/s for sebs.model 2) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real derivative="412"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="der(alas_torque)" valueReference="389" description="Rate of the ALAS torque (its SMA lag) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="N.m/s" derivative="283"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="der(eapb_electrostatic_force)" valueReference="390" description="Rate of the EAP band&apos;s electrostatic force (its charging lag) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous">
      <Real unit="N/s" derivative="285"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="armature[1]" valueReference="391" description="Armature of joint 1 (hip_adduction): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-3"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="armature[2]" valueReference="392" description="Armature of joint 2 (hip_rotation): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-3"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="armature[3]" valueReference="393" description="Armature of joint 3 (hip_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-3"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="armature[4]" valueReference="394" description="Armature of joint 4 (knee_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="armature[5]" valueReference="395" description="Armature of joint 5 (ankle_adduction): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-4"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="armature[6]" valueReference="396" description="Armature of joint 6 (ankle_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-4"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="armature[7]" valueReference="397" description="Armature of joint 7 (ankle_rotation): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-4"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="armature[8]" valueReference="398" description="Armature of joint 8 (toe_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="end_stop_lower[1]" valueReference="399" description="Lower end stop of joint 1 (hip_adduction) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[1]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-8.726646259971648E-1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="end_stop_lower[2]" valueReference="400" description="Lower end stop of joint 2 (hip_rotation) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[2]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-1.1344640137963142E0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="end_stop_lower[3]" valueReference="401" description="Lower end stop of joint 3 (hip_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[3]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.981317007977318E-1"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="end_stop_lower[4]" valueReference="402" description="Lower end stop of joint 4 (knee_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[4]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-2.792526803190927E0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="end_stop_lower[5]" valueReference="403" description="Lower end stop of joint 5 (ankle_adduction) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[5]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.235987755982988E-1"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="end_stop_lower[6]" valueReference="404" description="Lower end stop of joint 6 (ankle_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[6]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-9.599310885968813E-1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="end_stop_lower[7]" valueReference="405" description="Lower end stop of joint 7 (ankle_rotation) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[7]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-6.981317007977318E-1"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="end_stop_lower[8]" valueReference="406" description="Lower end stop of joint 8 (toe_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[8]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-8.726646259971648E-1"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="end_stop_upper[1]" valueReference="407" description="Upper end stop of joint 1 (hip_adduction) once its wall has broken; &gt;= q_upper[1]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.1344640137963142E0"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="end_stop_upper[2]" valueReference="408" description="Upper end stop of joint 2 (hip_rotation) once its wall has broken; &gt;= q_upper[2]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="9.599310885968813E-1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="end_stop_upper[3]" valueReference="409" description="Upper end stop of joint 3 (hip_flexion) once its wall has broken; &gt;= q_upper[3]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="2.443460952792061E0"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="end_stop_upper[4]" valueReference="410" description="Upper end stop of joint 4 (knee_flexion) once its wall has broken; &gt;= q_upper[4]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="3.839724354387525E-1"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="end_stop_upper[5]" valueReference="411" description="Upper end stop of joint 5 (ankle_adduction) once its wall has broken; &gt;= q_upper[5]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="6.108652381980153E-1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="end_stop_upper[6]" valueReference="412" description="Upper end stop of joint 6 (ankle_flexion) once its wall has broken; &gt;= q_upper[6]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="6.981317007977318E-1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="end_stop_upper[7]" valueReference="413" description="Upper end stop of joint 7 (ankle_rotation) once its wall has broken; &gt;= q_upper[7]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="5.235987755982988E-1"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="end_stop_upper[8]" valueReference="414" description="Upper end stop of joint 8 (toe_flexion) once its wall has broken; &gt;= q_upper[8]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="8.726646259971648E-1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="broken_damping[1]" valueReference="415" description="Residual damping of joint 1 (hip_adduction) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="broken_damping[2]" valueReference="416" description="Residual damping of joint 2 (hip_rotation) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="broken_damping[3]" valueReference="417" description="Residual damping of joint 3 (hip_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="broken_damping[4]" valueReference="418" description="Residual damping of joint 4 (knee_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="broken_damping[5]" valueReference="419" description="Residual damping of joint 5 (ankle_adduction) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="broken_damping[6]" valueReference="420" description="Residual damping of joint 6 (ankle_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="broken_damping[7]" valueReference="421" description="Residual damping of joint 7 (ankle_rotation) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="broken_damping[8]" valueReference="422" description="Residual damping of joint 8 (toe_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed">
      <Real declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="break_time[1]" valueReference="423" description="When joint 1 (hip_adduction) broke; 0 while broken[1] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="break_time[2]" valueReference="424" description="When joint 2 (hip_rotation) broke; 0 while broken[2] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="break_time[3]" valueReference="425" description="When joint 3 (hip_flexion) broke; 0 while broken[3] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="break_time[4]" valueReference="426" description="When joint 4 (knee_flexion) broke; 0 while broken[4] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="break_time[5]" valueReference="427" description="When joint 5 (ankle_adduction) broke; 0 while broken[5] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="break_time[6]" valueReference="428" description="When joint 6 (ankle_flexion) broke; 0 while broken[6] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="break_time[7]" valueReference="429" description="When joint 7 (ankle_rotation) broke; 0 while broken[7] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="break_time[8]" valueReference="430" description="When joint 8 (toe_flexion) broke; 0 while broken[8] is false" causality="output" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="terminate_on_break" valueReference="17" description="End the simulation at the first break: the step ends there with the outputs at the break and asks the master to stop (FMI 2.0 Co-Simulation: fmi2Discard with fmi2Terminated = true; FMI 3.0: terminateSimulation; Model Exchange: the event update&apos;s terminateSimulation). false: a broken joint goes on, held by its end stops" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="alas.lever_arm" valueReference="431" description="Lever arm of each of the two ALAS cuffs: the distance between the two pads by which a cuff carries the ALAS torque onto its segment as a couple (pad force |alas_torque| / alas.lever_arm). A placeholder: 0.1 m, plausible 0.05..0.15 m" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1E-2" max="5E-1" start="1E-1"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="sebs_waist_anchor_force[1]" valueReference="432" description="Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="sebs_waist_anchor_force[2]" valueReference="433" description="Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="sebs_waist_anchor_force[3]" valueReference="434" description="Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="sebs_waist_anchor_force_magnitude" valueReference="435" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="sebs_thigh_guide_force[1]" valueReference="436" description="Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="sebs_thigh_guide_force[2]" valueReference="437" description="Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="sebs_thigh_guide_force[3]" valueReference="438" description="Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="sebs_thigh_guide_force_magnitude" valueReference="439" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="sebs_shank_guide_force[1]" valueReference="440" description="Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="sebs_shank_guide_force[2]" valueReference="441" description="Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="sebs_shank_guide_force[3]" valueReference="442" description="Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="sebs_shank_guide_force_magnitude" valueReference="443" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="sebs_foot_anchor_force[1]" valueReference="444" description="Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="sebs_foot_anchor_force[2]" valueReference="445" description="Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="sebs_foot_anchor_force[3]" valueReference="446" description="Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="sebs_foot_anchor_force_magnitude" valueReference="447" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s foot anchor (point sebs_foot)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="eapb_thigh_anchor_force[1]" valueReference="448" description="Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="eapb_thigh_anchor_force[2]" valueReference="449" description="Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="eapb_thigh_anchor_force[3]" valueReference="450" description="Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="eapb_thigh_anchor_force_magnitude" valueReference="451" description="Magnitude of the leg device&apos;s force on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="eapb_shank_anchor_force[1]" valueReference="452" description="Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="eapb_shank_anchor_force[2]" valueReference="453" description="Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="eapb_shank_anchor_force[3]" valueReference="454" description="Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="eapb_shank_anchor_force_magnitude" valueReference="455" description="Magnitude of the leg device&apos;s force on the leg at the EAP band&apos;s distal anchor (point eapb_shank)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="alas_shank_cuff[1,1]" valueReference="456" description="Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="alas_shank_cuff[1,2]" valueReference="457" description="Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="alas_shank_cuff[1,3]" valueReference="458" description="Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="alas_shank_cuff[2,1]" valueReference="459" description="Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="alas_shank_cuff[2,2]" valueReference="460" description="Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="alas_shank_cuff[2,3]" valueReference="461" description="Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="alas_shank_cuff_force[1,1]" valueReference="462" description="Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="alas_shank_cuff_force[1,2]" valueReference="463" description="Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="alas_shank_cuff_force[1,3]" valueReference="464" description="Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="alas_shank_cuff_force[2,1]" valueReference="465" description="Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="alas_shank_cuff_force[2,2]" valueReference="466" description="Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="alas_shank_cuff_force[2,3]" valueReference="467" description="Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="alas_shank_cuff_force_magnitude" valueReference="468" description="Magnitude of the leg device&apos;s force on the leg at each pad of the ALAS cuff proximal of alas.joint (on the shank), |alas_torque| / alas.lever_arm" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="alas_foot_cuff[1,1]" valueReference="469" description="Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="alas_foot_cuff[1,2]" valueReference="470" description="Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="alas_foot_cuff[1,3]" valueReference="471" description="Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="alas_foot_cuff[2,1]" valueReference="472" description="Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="alas_foot_cuff[2,2]" valueReference="473" description="Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="alas_foot_cuff[2,3]" valueReference="474" description="Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="alas_foot_cuff_force[1,1]" valueReference="475" description="Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="alas_foot_cuff_force[1,2]" valueReference="476" description="Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="alas_foot_cuff_force[1,3]" valueReference="477" description="Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="alas_foot_cuff_force[2,1]" valueReference="478" description="Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="alas_foot_cuff_force[2,2]" valueReference="479" description="Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="alas_foot_cuff_force[2,3]" valueReference="480" description="Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="alas_foot_cuff_force_magnitude" valueReference="481" description="Magnitude of the leg device&apos;s force on the leg at each pad of the ALAS cuff distal of alas.joint (on the foot side), |alas_torque| / alas.lever_arm" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="parameter_set" valueReference="7" description="Parameter set: anatomical (1), the shipped defaults; paper_fit (2): The band routing and the toe&apos;s stiffness fitted to the paper&apos;s outcomes (Fig. 8&apos;s steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: sebs.foot_anchor[3] = 0.09, sebs.full_length = 1.074496, sebs.shank_guide[1] = 0.25, sebs.shank_guide[2] = -0.08, sebs.thigh_guide[1] = 0.1, sebs.thigh_guide[2] = -0.09, sebs.waist_anchor[2] = 0.2, stiffness[8] = 15. With paper_fit, a covered parameter still at its anatomical start value takes the fitted value; one set to any other value keeps it" causality="parameter" variability="fixed">
      <Enumeration declaredType="ParameterSet" min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="body_height" valueReference="482" description="Body height (stature), used with scaling = from_body; default 1.524 m, the paper&apos;s subject as de Leva&apos;s regression reads Table I (least squares); allowed: every stature of ANSUR II (1.409-1.993 m) with a margin" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="1.4E0" max="2.1E0" start="1.524E0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="body_mass" valueReference="483" description="Body mass, used with scaling = from_body; default 74.7 kg, the paper&apos;s subject as de Leva&apos;s regression reads Table II (least squares); allowed: every body mass of ANSUR II (35.8-144.2 kg) with a margin" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="35.0" max="150.0" start="7.47E1"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="scaling" valueReference="8" description="Where the segments come from: explicit (1), their parameters dh_a, mass, com, inertia (Tables I and II); from_body (2), body_height and body_mass by de Leva (1996, J. Biomech. 29:1223, Table 4, men): thigh, shank, foot and toes, with the band&apos;s and the EAP band&apos;s attachment points and path lengths and the ALAS cuffs&apos; lever arm scaled with their segments. derived.* shows the values used" causality="parameter" variability="fixed">
      <Enumeration declaredType="Scaling" min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="derived.dh_a[1]" valueReference="484" description="Modified-DH length a_(i-1) before joint 1 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="derived.dh_a[2]" valueReference="485" description="Modified-DH length a_(i-1) before joint 2 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="derived.dh_a[3]" valueReference="486" description="Modified-DH length a_(i-1) before joint 3 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="derived.dh_a[4]" valueReference="487" description="Modified-DH length a_(i-1) before joint 4 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="derived.dh_a[5]" valueReference="488" description="Modified-DH length a_(i-1) before joint 5 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="derived.dh_a[6]" valueReference="489" description="Modified-DH length a_(i-1) before joint 6 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="derived.dh_a[7]" valueReference="490" description="Modified-DH length a_(i-1) before joint 7 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="derived.dh_a[8]" valueReference="491" description="Modified-DH length a_(i-1) before joint 8 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="derived.mass[1]" valueReference="492" description="Mass of link 1 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="derived.mass[2]" valueReference="493" description="Mass of link 2 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="derived.mass[3]" valueReference="494" description="Mass of link 3 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="derived.mass[4]" valueReference="495" description="Mass of link 4 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="derived.mass[5]" valueReference="496" description="Mass of link 5 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="derived.mass[6]" valueReference="497" description="Mass of link 6 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="derived.mass[7]" valueReference="498" description="Mass of link 7 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="derived.mass[8]" valueReference="499" description="Mass of link 8 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="derived.com[1,1]" valueReference="500" description="Centre of gravity of link 1, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="derived.com[1,2]" valueReference="501" description="Centre of gravity of link 1, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="derived.com[1,3]" valueReference="502" description="Centre of gravity of link 1, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="derived.com[2,1]" valueReference="503" description="Centre of gravity of link 2, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="derived.com[2,2]" valueReference="504" description="Centre of gravity of link 2, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="derived.com[2,3]" valueReference="505" description="Centre of gravity of link 2, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="derived.com[3,1]" valueReference="506" description="Centre of gravity of link 3, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="derived.com[3,2]" valueReference="507" description="Centre of gravity of link 3, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="derived.com[3,3]" valueReference="508" description="Centre of gravity of link 3, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="derived.com[4,1]" valueReference="509" description="Centre of gravity of link 4, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="derived.com[4,2]" valueReference="510" description="Centre of gravity of link 4, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="derived.com[4,3]" valueReference="511" description="Centre of gravity of link 4, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="derived.com[5,1]" valueReference="512" description="Centre of gravity of link 5, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="derived.com[5,2]" valueReference="513" description="Centre of gravity of link 5, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="derived.com[5,3]" valueReference="514" description="Centre of gravity of link 5, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="derived.com[6,1]" valueReference="515" description="Centre of gravity of link 6, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="derived.com[6,2]" valueReference="516" description="Centre of gravity of link 6, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="derived.com[6,3]" valueReference="517" description="Centre of gravity of link 6, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="derived.com[7,1]" valueReference="518" description="Centre of gravity of link 7, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="derived.com[7,2]" valueReference="519" description="Centre of gravity of link 7, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="derived.com[7,3]" valueReference="520" description="Centre of gravity of link 7, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="derived.com[8,1]" valueReference="521" description="Centre of gravity of link 8, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="derived.com[8,2]" valueReference="522" description="Centre of gravity of link 8, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="derived.com[8,3]" valueReference="523" description="Centre of gravity of link 8, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="derived.inertia[1,1]" valueReference="524" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="derived.inertia[1,2]" valueReference="525" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="derived.inertia[1,3]" valueReference="526" description="Principal moment of inertia of link 1 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="derived.inertia[2,1]" valueReference="527" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="derived.inertia[2,2]" valueReference="528" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="derived.inertia[2,3]" valueReference="529" description="Principal moment of inertia of link 2 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="derived.inertia[3,1]" valueReference="530" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="derived.inertia[3,2]" valueReference="531" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="derived.inertia[3,3]" valueReference="532" description="Principal moment of inertia of link 3 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="derived.inertia[4,1]" valueReference="533" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="derived.inertia[4,2]" valueReference="534" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="derived.inertia[4,3]" valueReference="535" description="Principal moment of inertia of link 4 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="derived.inertia[5,1]" valueReference="536" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="derived.inertia[5,2]" valueReference="537" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="derived.inertia[5,3]" valueReference="538" description="Principal moment of inertia of link 5 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="derived.inertia[6,1]" valueReference="539" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="derived.inertia[6,2]" valueReference="540" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="derived.inertia[6,3]" valueReference="541" description="Principal moment of inertia of link 6 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="derived.inertia[7,1]" valueReference="542" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="derived.inertia[7,2]" valueReference="543" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="derived.inertia[7,3]" valueReference="544" description="Principal moment of inertia of link 7 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="derived.inertia[8,1]" valueReference="545" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="derived.inertia[8,2]" valueReference="546" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="derived.inertia[8,3]" valueReference="547" description="Principal moment of inertia of link 8 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Inertia" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="derived.sebs.waist_anchor[1]" valueReference="548" description="Elastic band&apos;s waist anchor in the hip base frame, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="derived.sebs.waist_anchor[2]" valueReference="549" description="Elastic band&apos;s waist anchor in the hip base frame, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="derived.sebs.waist_anchor[3]" valueReference="550" description="Elastic band&apos;s waist anchor in the hip base frame, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="derived.sebs.thigh_guide[1]" valueReference="551" description="Elastic band&apos;s thigh guide in the frame of link 3, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="derived.sebs.thigh_guide[2]" valueReference="552" description="Elastic band&apos;s thigh guide in the frame of link 3, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="derived.sebs.thigh_guide[3]" valueReference="553" description="Elastic band&apos;s thigh guide in the frame of link 3, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="derived.sebs.shank_guide[1]" valueReference="554" description="Elastic band&apos;s shank guide in the frame of link 4, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="derived.sebs.shank_guide[2]" valueReference="555" description="Elastic band&apos;s shank guide in the frame of link 4, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="derived.sebs.shank_guide[3]" valueReference="556" description="Elastic band&apos;s shank guide in the frame of link 4, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="derived.sebs.foot_anchor[1]" valueReference="557" description="Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="derived.sebs.foot_anchor[2]" valueReference="558" description="Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="derived.sebs.foot_anchor[3]" valueReference="559" description="Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="derived.sebs.rest_length" valueReference="560" description="Elastic band&apos;s rest length as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="derived.sebs.full_length" valueReference="561" description="Elastic band&apos;s path length at full extension as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="derived.eapb.thigh_anchor[1]" valueReference="562" description="EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="derived.eapb.thigh_anchor[2]" valueReference="563" description="EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="derived.eapb.thigh_anchor[3]" valueReference="564" description="EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="derived.eapb.shank_anchor[1]" valueReference="565" description="EAP band&apos;s distal anchor in the frame of link eapb.shank_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="derived.eapb.shank_anchor[2]" valueReference="566" description="EAP band&apos;s distal anchor in the frame of link eapb.shank_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="derived.eapb.shank_anchor[3]" valueReference="567" description="EAP band&apos;s distal anchor in the frame of link eapb.shank_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="derived.eapb.rest_length" valueReference="568" description="EAP band&apos;s rest length as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="derived.alas.lever_arm" valueReference="569" description="ALAS cuffs&apos; lever arm as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="215" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="216" dependencies="216" dependenciesKind="dependent"/>
      <Unknown index="217" dependencies="217" dependenciesKind="dependent"/>
      <Unknown index="218" dependencies="218" dependenciesKind="dependent"/>
      <Unknown index="219" dependencies="219" dependenciesKind="dependent"/>
      <Unknown index="220" dependencies="220" dependenciesKind="dependent"/>
      <Unknown index="221" dependencies="221" dependenciesKind="dependent"/>
      <Unknown index="222" dependencies="222" dependenciesKind="dependent"/>
      <Unknown index="223" dependencies="223" dependenciesKind="dependent"/>
      <Unknown index="224" dependencies="224" dependenciesKind="dependent"/>
      <Unknown index="225" dependencies="225" dependenciesKind="dependent"/>
      <Unknown index="226" dependencies="226" dependenciesKind="dependent"/>
      <Unknown index="227" dependencies="227" dependenciesKind="dependent"/>
      <Unknown index="228" dependencies="228" dependenciesKind="dependent"/>
      <Unknown index="229" dependencies="229" dependenciesKind="dependent"/>
      <Unknown index="230" dependencies="230" dependenciesKind="dependent"/>
      <Unknown index="231" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="215 216 217 218 219 220 221 222 283 285 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="215 223" dependenciesKind="dependent dependent"/>
      <Unknown index="240" dependencies="216 224" dependenciesKind="dependent dependent"/>
      <Unknown index="241" dependencies="217 225" dependenciesKind="dependent dependent"/>
      <Unknown index="242" dependencies="218 226" dependenciesKind="dependent dependent"/>
      <Unknown index="243" dependencies="219 227" dependenciesKind="dependent dependent"/>
      <Unknown index="244" dependencies="220 228" dependenciesKind="dependent dependent"/>
      <Unknown index="245" dependencies="221 229" dependenciesKind="dependent dependent"/>
      <Unknown index="246" dependencies="222 230" dependenciesKind="dependent dependent"/>
      <Unknown index="247" dependencies="215 216 217 218 219 220 221 222 223" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="216 217 218 219 220 221 222 224" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="216 217 218 219 220 221 222 225" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="216 217 218 219 220 221 222 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="216 217 218 219 220 221 222 227" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="216 217 218 219 220 221 222 228" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="216 217 218 219 220 221 222 229" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="216 217 218 219 220 221 222 230" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="256" dependencies="216" dependenciesKind="dependent"/>
      <Unknown index="257" dependencies="217" dependenciesKind="dependent"/>
      <Unknown index="258" dependencies="218" dependenciesKind="dependent"/>
      <Unknown index="259" dependencies="219" dependenciesKind="dependent"/>
      <Unknown index="260" dependencies="220" dependenciesKind="dependent"/>
      <Unknown index="261" dependencies="221" dependenciesKind="dependent"/>
      <Unknown index="262" dependencies="222" dependenciesKind="dependent"/>
      <Unknown index="263" dependencies="209 210 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="209 210 211 212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="209 210 211 212 213 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="412" dependenciesKind="dependent"/>
      <Unknown index="283" dependencies="283" dependenciesKind="dependent"/>
      <Unknown index="284" dependencies="216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="285" dependenciesKind="dependent"/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="288" dependencies="" dependenciesKind=""/>
      <Unknown index="289" dependencies="" dependenciesKind=""/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="" dependenciesKind=""/>
      <Unknown index="292" dependencies="" dependenciesKind=""/>
      <Unknown index="293" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="296" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="297" dependencies="216 217" dependenciesKind="dependent dependent"/>
      <Unknown index="298" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="216 217 218" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="301" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="216 217 218" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="304" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="305" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="216 217 218" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="307" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="311" dependencies="" dependenciesKind=""/>
      <Unknown index="312" dependencies="" dependenciesKind=""/>
      <Unknown index="313" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="314" dependencies="215 216" dependenciesKind="dependent dependent"/>
      <Unknown index="315" dependencies="215 216" dependenciesKind="dependent dependent"/>
      <Unknown index="316" dependencies="215 216" dependenciesKind="dependent dependent"/>
      <Unknown index="317" dependencies="215 216" dependenciesKind="dependent dependent"/>
      <Unknown index="318" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="319" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="320" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="321" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="322" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="323" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="215 216 217 218 219" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="215 216 217 218 219" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="215 216 217 218 219" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="215 216 217 218 219" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="215 216 217 218 219 220" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="331" dependencies="215 216 217 218 219 220" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="332" dependencies="215 216 217 218 219 220" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="333" dependencies="215 216 217 218 219 220" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="334" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="335" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="336" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="337" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="338" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="339" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="340" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="341" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="342" dependencies="" dependenciesKind=""/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="346" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="347" dependencies="216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="349" dependencies="215 216 217" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="350" dependencies="216 217" dependenciesKind="dependent dependent"/>
      <Unknown index="351" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="352" dependencies="215 216 217 218" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="353" dependencies="216 217 218" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="354" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="212 213 214 215 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="212 213 214 216 217 218 219 220 221 222 369" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="216 217 218 219 220 221 222 223 224 225 226 227 228 229 230" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="215 216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="371" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="372" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="373" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="374" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="375" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="376" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="377" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="378" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="379" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="380" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="381" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="382" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="383" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="384" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="385" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="386" dependencies="215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 412 283 285"/>
      <Unknown index="400" dependencies="412" dependenciesKind="dependent"/>
      <Unknown index="401" dependencies="412" dependenciesKind="dependent"/>
      <Unknown index="402" dependencies="206 412" dependenciesKind="dependent dependent"/>
      <Unknown index="448" dependencies="" dependenciesKind=""/>
      <Unknown index="449" dependencies="" dependenciesKind=""/>
      <Unknown index="450" dependencies="" dependenciesKind=""/>
      <Unknown index="451" dependencies="" dependenciesKind=""/>
      <Unknown index="452" dependencies="" dependenciesKind=""/>
      <Unknown index="453" dependencies="" dependenciesKind=""/>
      <Unknown index="454" dependencies="" dependenciesKind=""/>
      <Unknown index="455" dependencies="" dependenciesKind=""/>
      <Unknown index="458" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="215 216 217 218 219 220 221 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="215 216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="215 216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="215 216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="215 216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="216 217 218 219 220 221 222 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="215 216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="216 217 218 219 220 221" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="215 216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="215 216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="215 216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="215 216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="216 217 218 219 220 283" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="283" dependenciesKind="dependent"/>
      <Unknown index="495" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="215 216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="216 217 218 219 220 221 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="215 216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="502" dependencies="215 216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="503" dependencies="216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="504" dependencies="215 216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="505" dependencies="215 216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="506" dependencies="216 217 218 219 220 221 222 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="507" dependencies="283" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="223" dependencies="223" dependenciesKind="dependent"/>
      <Unknown index="224" dependencies="224" dependenciesKind="dependent"/>
      <Unknown index="225" dependencies="225" dependenciesKind="dependent"/>
      <Unknown index="226" dependencies="226" dependenciesKind="dependent"/>
      <Unknown index="227" dependencies="227" dependenciesKind="dependent"/>
      <Unknown index="228" dependencies="228" dependenciesKind="dependent"/>
      <Unknown index="229" dependencies="229" dependenciesKind="dependent"/>
      <Unknown index="230" dependencies="230" dependenciesKind="dependent"/>
      <Unknown index="404" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="405" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="406" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="407" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="408" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="409" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="198 199 200 201 202 203 204 205 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 283 285 369 412" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="206 412" dependenciesKind="dependent dependent"/>
      <Unknown index="414" dependencies="207 283" dependenciesKind="dependent dependent"/>
      <Unknown index="415" dependencies="208 285" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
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
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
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
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
