<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Leg" instantiationToken="{aa27fbfa-7e57-792e-900b-b9f5363b2160}" description="STAMAS astronaut leg (8 joints, Table I/II of the paper) with passive joints, breakable range-of-motion walls and the leg exercise device: elastic bands with SMA actuators (SEBS), ankle lateral actuation (ALAS) and electroactive polymer bands (EAPB)" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi3 0.2.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Leg" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Leg" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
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
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Position" quantity="Position" unit="m"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="Inertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Energy" quantity="Energy" unit="J"/>
    <Float64Type name="Voltage" quantity="Voltage" unit="V"/>
    <Float64Type name="RotationalStiffness" quantity="RotationalSpringConstant" unit="N.m/rad"/>
    <Float64Type name="RotationalDamping" quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Temperature" quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    <EnumerationType name="Solver">
      <Item name="rk4" value="1" description="Classical RK4 on a fixed grid of max_step (constant cost, for real time)"/>
      <Item name="dormand_prince" value="2" description="Adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks (robust when broken joints let the leg reach stiff poses)"/>
    </EnumerationType>
    <EnumerationType name="LegJoint">
      <Item name="hip_adduction" value="1" description="Joint 1 (hip_adduction, Table I order)"/>
      <Item name="hip_rotation" value="2" description="Joint 2 (hip_rotation, Table I order)"/>
      <Item name="hip_flexion" value="3" description="Joint 3 (hip_flexion, Table I order)"/>
      <Item name="knee_flexion" value="4" description="Joint 4 (knee_flexion, Table I order)"/>
      <Item name="ankle_adduction" value="5" description="Joint 5 (ankle_adduction, Table I order)"/>
      <Item name="ankle_flexion" value="6" description="Joint 6 (ankle_flexion, Table I order)"/>
      <Item name="ankle_rotation" value="7" description="Joint 7 (ankle_rotation, Table I order)"/>
      <Item name="toe_flexion" value="8" description="Joint 8 (toe_flexion, Table I order)"/>
    </EnumerationType>
    <EnumerationType name="LegLink">
      <Item name="link1" value="1" description="Link 1, moved by joint 1 (hip_adduction)"/>
      <Item name="link2" value="2" description="Link 2, moved by joint 2 (hip_rotation)"/>
      <Item name="link3" value="3" description="Link 3, moved by joint 3 (hip_flexion)"/>
      <Item name="link4" value="4" description="Link 4, moved by joint 4 (knee_flexion)"/>
      <Item name="link5" value="5" description="Link 5, moved by joint 5 (ankle_adduction)"/>
      <Item name="link6" value="6" description="Link 6, moved by joint 6 (ankle_flexion)"/>
      <Item name="link7" value="7" description="Link 7, moved by joint 7 (ankle_rotation)"/>
      <Item name="link8" value="8" description="Link 8, moved by joint 8 (toe_flexion)"/>
    </EnumerationType>
    <EnumerationType name="ForceLink">
      <Item name="none" value="0" description="No external force"/>
      <Item name="link1" value="1" description="Link 1, moved by joint 1 (hip_adduction)"/>
      <Item name="link2" value="2" description="Link 2, moved by joint 2 (hip_rotation)"/>
      <Item name="link3" value="3" description="Link 3, moved by joint 3 (hip_flexion)"/>
      <Item name="link4" value="4" description="Link 4, moved by joint 4 (knee_flexion)"/>
      <Item name="link5" value="5" description="Link 5, moved by joint 5 (ankle_adduction)"/>
      <Item name="link6" value="6" description="Link 6, moved by joint 6 (ankle_flexion)"/>
      <Item name="link7" value="7" description="Link 7, moved by joint 7 (ankle_rotation)"/>
      <Item name="link8" value="8" description="Link 8, moved by joint 8 (toe_flexion)"/>
    </EnumerationType>
    <EnumerationType name="SebsModel">
      <Item name="lag" value="1" description="first-order lag of the SMA force"/>
      <Item name="phase_fraction" value="2" description="SMA wire with hysteresis (thermal model, Liang-Rogers phase fraction)"/>
    </EnumerationType>
    <EnumerationType name="ParameterSet">
      <Item name="anatomical" value="1" description="The shipped defaults: the paper&apos;s values and our sourced or placeholder values (fmu-leg/README.md)"/>
      <Item name="paper_fit" value="2" description="The band routing and the toe&apos;s stiffness fitted to the paper&apos;s outcomes (Fig. 8&apos;s steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: sebs.foot_anchor[3] = 0.09, sebs.full_length = 1.074496, sebs.shank_guide[1] = 0.25, sebs.shank_guide[2] = -0.08, sebs.thigh_guide[1] = 0.1, sebs.thigh_guide[2] = -0.09, sebs.waist_anchor[2] = 0.2, stiffness[8] = 15"/>
    </EnumerationType>
    <EnumerationType name="Scaling">
      <Item name="explicit" value="1" description="The segments as their parameters give them (the Leg: dh_a, mass, com, inertia, Tables I and II)"/>
      <Item name="from_body" value="2" description="The segments from body_height and body_mass (de Leva 1996, Table 4, men), the devices&apos; attachment points with them"/>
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
    <Float64 name="dh_alpha" valueReference="1" description="dh_alpha[1]: Table I modified-DH twist alpha_(i-1) before joint 1 (hip_adduction); dh_alpha[2]: Table I modified-DH twist alpha_(i-1) before joint 2 (hip_rotation); dh_alpha[3]: Table I modified-DH twist alpha_(i-1) before joint 3 (hip_flexion); dh_alpha[4]: Table I modified-DH twist alpha_(i-1) before joint 4 (knee_flexion); dh_alpha[5]: Table I modified-DH twist alpha_(i-1) before joint 5 (ankle_adduction); dh_alpha[6]: Table I modified-DH twist alpha_(i-1) before joint 6 (ankle_flexion); dh_alpha[7]: Table I modified-DH twist alpha_(i-1) before joint 7 (ankle_rotation); dh_alpha[8]: Table I modified-DH twist alpha_(i-1) before joint 8 (toe_flexion)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0 1.5707963267948966E0 1.5707963267948966E0 0.0 -1.5707963267948966E0 1.5707963267948966E0 -1.5707963267948966E0 1.5707963267948966E0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="dh_a" valueReference="2" description="dh_a[1]: Table I modified-DH length a_(i-1) before joint 1 (hip_adduction); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[2]: Table I modified-DH length a_(i-1) before joint 2 (hip_rotation); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[3]: Table I modified-DH length a_(i-1) before joint 3 (hip_flexion); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[4]: Table I modified-DH length a_(i-1) before joint 4 (knee_flexion); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[5]: Table I modified-DH length a_(i-1) before joint 5 (ankle_adduction); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[6]: Table I modified-DH length a_(i-1) before joint 6 (ankle_flexion); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[7]: Table I modified-DH length a_(i-1) before joint 7 (ankle_rotation); at most 1 m (Table I&apos;s longest is 0.393 m); dh_a[8]: Table I modified-DH length a_(i-1) before joint 8 (toe_flexion); at most 1 m (Table I&apos;s longest is 0.393 m)" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 3.93E-1 3.63E-1 0.0 0.0 -1.5E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="dh_theta" valueReference="3" description="dh_theta[1]: Table I modified-DH angle offset theta of joint 1 (hip_adduction); dh_theta[2]: Table I modified-DH angle offset theta of joint 2 (hip_rotation); dh_theta[3]: Table I modified-DH angle offset theta of joint 3 (hip_flexion); dh_theta[4]: Table I modified-DH angle offset theta of joint 4 (knee_flexion); dh_theta[5]: Table I modified-DH angle offset theta of joint 5 (ankle_adduction); dh_theta[6]: Table I modified-DH angle offset theta of joint 6 (ankle_flexion); dh_theta[7]: Table I modified-DH angle offset theta of joint 7 (ankle_rotation); dh_theta[8]: Table I modified-DH angle offset theta of joint 8 (toe_flexion)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="0.0 1.5707963267948966E0 1.5707963267948966E0 0.0 0.0 -1.5707963267948966E0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="dh_d" valueReference="4" description="dh_d[1]: Table I modified-DH offset d of joint 1 (hip_adduction); at most 1 m; dh_d[2]: Table I modified-DH offset d of joint 2 (hip_rotation); at most 1 m; dh_d[3]: Table I modified-DH offset d of joint 3 (hip_flexion); at most 1 m; dh_d[4]: Table I modified-DH offset d of joint 4 (knee_flexion); at most 1 m; dh_d[5]: Table I modified-DH offset d of joint 5 (ankle_adduction); at most 1 m; dh_d[6]: Table I modified-DH offset d of joint 6 (ankle_flexion); at most 1 m; dh_d[7]: Table I modified-DH offset d of joint 7 (ankle_rotation); at most 1 m; dh_d[8]: Table I modified-DH offset d of joint 8 (toe_flexion); at most 1 m" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="mass" valueReference="5" description="mass[1]: Mass of link 1 (moved by joint 1, hip_adduction); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[2]: Mass of link 2 (moved by joint 2, hip_rotation); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[3]: Mass of link 3 (moved by joint 3, hip_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[4]: Mass of link 4 (moved by joint 4, knee_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[5]: Mass of link 5 (moved by joint 5, ankle_adduction); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[6]: Mass of link 6 (moved by joint 6, ankle_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[7]: Mass of link 7 (moved by joint 7, ankle_rotation); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg); mass[8]: Mass of link 8 (moved by joint 8, toe_flexion); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II&apos;s thigh: 10.34 kg)" causality="parameter" variability="fixed" declaredType="Mass" unit="kg" min="0.0" max="50.0" start="0.0 0.0 1.034E1 4.04E0 0.0 0.0 1.01E0 2.166E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="com" valueReference="6" description="com[1,1]: Centre of gravity of link 1, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[1,2]: Centre of gravity of link 1, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[1,3]: Centre of gravity of link 1, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[2,1]: Centre of gravity of link 2, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[2,2]: Centre of gravity of link 2, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[2,3]: Centre of gravity of link 2, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[3,1]: Centre of gravity of link 3, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[3,2]: Centre of gravity of link 3, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[3,3]: Centre of gravity of link 3, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[4,1]: Centre of gravity of link 4, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[4,2]: Centre of gravity of link 4, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[4,3]: Centre of gravity of link 4, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[5,1]: Centre of gravity of link 5, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[5,2]: Centre of gravity of link 5, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[5,3]: Centre of gravity of link 5, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[6,1]: Centre of gravity of link 6, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[6,2]: Centre of gravity of link 6, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[6,3]: Centre of gravity of link 6, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[7,1]: Centre of gravity of link 7, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[7,2]: Centre of gravity of link 7, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[7,3]: Centre of gravity of link 7, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[8,1]: Centre of gravity of link 8, x in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[8,2]: Centre of gravity of link 8, y in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m); com[8,3]: Centre of gravity of link 8, z in the link frame; at most 1 m (Table II&apos;s farthest: 0.1815 m)" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 1.815E-1 0.0 0.0 1.675E-1 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 -7E-2 0.0 0.0 -3.46E-2 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="inertia" valueReference="7" description="inertia[1,1]: Principal moment of inertia of link 1 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[1,2]: Principal moment of inertia of link 1 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[1,3]: Principal moment of inertia of link 1 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[2,1]: Principal moment of inertia of link 2 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[2,2]: Principal moment of inertia of link 2 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[2,3]: Principal moment of inertia of link 2 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[3,1]: Principal moment of inertia of link 3 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[3,2]: Principal moment of inertia of link 3 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[3,3]: Principal moment of inertia of link 3 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[4,1]: Principal moment of inertia of link 4 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[4,2]: Principal moment of inertia of link 4 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[4,3]: Principal moment of inertia of link 4 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[5,1]: Principal moment of inertia of link 5 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[5,2]: Principal moment of inertia of link 5 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[5,3]: Principal moment of inertia of link 5 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[6,1]: Principal moment of inertia of link 6 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[6,2]: Principal moment of inertia of link 6 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[6,3]: Principal moment of inertia of link 6 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[7,1]: Principal moment of inertia of link 7 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[7,2]: Principal moment of inertia of link 7 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[7,3]: Principal moment of inertia of link 7 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[8,1]: Principal moment of inertia of link 8 about its centre of gravity, link-frame x axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[8,2]: Principal moment of inertia of link 8 about its centre of gravity, link-frame y axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2); inertia[8,3]: Principal moment of inertia of link 8 about its centre of gravity, link-frame z axis; at most 5 kg.m2 (Table II&apos;s largest: 0.178 kg.m2)" causality="parameter" variability="fixed" declaredType="Inertia" unit="kg.m2" min="0.0" max="5.0" start="0.0 0.0 0.0 0.0 0.0 0.0 4.646E-2 1.6898E-1 1.7809E-1 7.2E-3 6.181E-2 6.271E-2 0.0 0.0 0.0 0.0 0.0 0.0 8.7E-4 4.71E-3 4.88E-3 1E-4 2E-4 1E-4">
      <Dimension start="8"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="gravity" valueReference="8" description="gravity[1]: Gravity, x in the hip base frame; gravity[2]: Gravity, y in the hip base frame; gravity[3]: Gravity, z in the hip base frame" causality="parameter" variability="fixed" declaredType="Acceleration" unit="m/s2" min="-100.0" max="100.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="stiffness" valueReference="9" description="stiffness[1]: Passive stiffness of joint 1 (hip_adduction); stiffness[2]: Passive stiffness of joint 2 (hip_rotation); stiffness[3]: Passive stiffness of joint 3 (hip_flexion); stiffness[4]: Passive stiffness of joint 4 (knee_flexion); stiffness[5]: Passive stiffness of joint 5 (ankle_adduction); stiffness[6]: Passive stiffness of joint 6 (ankle_flexion); stiffness[7]: Passive stiffness of joint 7 (ankle_rotation); stiffness[8]: Passive stiffness of joint 8 (toe_flexion)" causality="parameter" variability="fixed" declaredType="RotationalStiffness" unit="N.m/rad" min="0.0" max="100000.0" start="15.0 15.0 15.0 9.5E0 11.0 15.0 15.0 15.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="damping_ratio" valueReference="10" description="damping_ratio[1]: Passive damping of joint 1 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[2]: Passive damping of joint 2 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[3]: Passive damping of joint 3 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[4]: Passive damping of joint 4 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[5]: Passive damping of joint 5 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[6]: Passive damping of joint 6 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[7]: Passive damping of joint 7 as a fraction of critical, 2 sqrt(k M_ii); damping_ratio[8]: Passive damping of joint 8 as a fraction of critical, 2 sqrt(k M_ii)" causality="parameter" variability="fixed" unit="1" min="0.0" max="10.0" start="6E-2 6E-2 6E-2 6E-2 6E-2 6E-2 6E-2 6E-2">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="q_relaxed" valueReference="11" description="q_relaxed[1]: Relaxed pose: rest angle of joint 1&apos;s passive spring, within its range of motion (Table II); q_relaxed[2]: Relaxed pose: rest angle of joint 2&apos;s passive spring, within its range of motion (Table II); q_relaxed[3]: Relaxed pose: rest angle of joint 3&apos;s passive spring, within its range of motion (Table II); q_relaxed[4]: Relaxed pose: rest angle of joint 4&apos;s passive spring, within its range of motion (Table II); q_relaxed[5]: Relaxed pose: rest angle of joint 5&apos;s passive spring, within its range of motion (Table II); q_relaxed[6]: Relaxed pose: rest angle of joint 6&apos;s passive spring, within its range of motion (Table II); q_relaxed[7]: Relaxed pose: rest angle of joint 7&apos;s passive spring, within its range of motion (Table II); q_relaxed[8]: Relaxed pose: rest angle of joint 8&apos;s passive spring, within its range of motion (Table II)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-2.443460952792061E0" max="2.0943951023931953E0" start="0.0 0.0 0.0 0.0 0.0 0.0 -3.141592653589793E-1 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="q_start" valueReference="12" description="q_start[1]: Initial angle of joint 1 (hip_adduction), within its range of motion (Table II); q_start[2]: Initial angle of joint 2 (hip_rotation), within its range of motion (Table II); q_start[3]: Initial angle of joint 3 (hip_flexion), within its range of motion (Table II); q_start[4]: Initial angle of joint 4 (knee_flexion), within its range of motion (Table II); q_start[5]: Initial angle of joint 5 (ankle_adduction), within its range of motion (Table II); q_start[6]: Initial angle of joint 6 (ankle_flexion), within its range of motion (Table II); q_start[7]: Initial angle of joint 7 (ankle_rotation), within its range of motion (Table II); q_start[8]: Initial angle of joint 8 (toe_flexion), within its range of motion (Table II)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-2.443460952792061E0" max="2.0943951023931953E0" start="0.0 0.0 0.0 0.0 0.0 0.0 -3.141592653589793E-1 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="qd_start" valueReference="13" description="qd_start[1]: Initial velocity of joint 1 (hip_adduction); qd_start[2]: Initial velocity of joint 2 (hip_rotation); qd_start[3]: Initial velocity of joint 3 (hip_flexion); qd_start[4]: Initial velocity of joint 4 (knee_flexion); qd_start[5]: Initial velocity of joint 5 (ankle_adduction); qd_start[6]: Initial velocity of joint 6 (ankle_flexion); qd_start[7]: Initial velocity of joint 7 (ankle_rotation); qd_start[8]: Initial velocity of joint 8 (toe_flexion)" causality="parameter" variability="fixed" declaredType="AngularVelocity" unit="rad/s" displayUnit="deg/s" min="-1000.0" max="1000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="q_lower" valueReference="14" description="q_lower[1]: Lower range-of-motion limit of joint 1 (wall); q_lower[2]: Lower range-of-motion limit of joint 2 (wall); q_lower[3]: Lower range-of-motion limit of joint 3 (wall); q_lower[4]: Lower range-of-motion limit of joint 4 (wall); q_lower[5]: Lower range-of-motion limit of joint 5 (wall); q_lower[6]: Lower range-of-motion limit of joint 6 (wall); q_lower[7]: Lower range-of-motion limit of joint 7 (wall); q_lower[8]: Lower range-of-motion limit of joint 8 (wall)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-5.235987755982988E-1 -7.853981633974483E-1 -3.490658503988659E-1 -2.443460952792061E0 -1.7453292519943295E-1 -6.108652381980153E-1 -3.490658503988659E-1 -5.235987755982988E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="q_upper" valueReference="15" description="q_upper[1]: Upper range-of-motion limit of joint 1 (wall); q_upper[2]: Upper range-of-motion limit of joint 2 (wall); q_upper[3]: Upper range-of-motion limit of joint 3 (wall); q_upper[4]: Upper range-of-motion limit of joint 4 (wall); q_upper[5]: Upper range-of-motion limit of joint 5 (wall); q_upper[6]: Upper range-of-motion limit of joint 6 (wall); q_upper[7]: Upper range-of-motion limit of joint 7 (wall); q_upper[8]: Upper range-of-motion limit of joint 8 (wall)" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="7.853981633974483E-1 6.108652381980153E-1 2.0943951023931953E0 3.490658503988659E-2 2.617993877991494E-1 3.490658503988659E-1 1.7453292519943295E-1 5.235987755982988E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="wall_stiffness" valueReference="16" description="wall_stiffness[1]: Stiffness of joint 1&apos;s limit walls; wall_stiffness[2]: Stiffness of joint 2&apos;s limit walls; wall_stiffness[3]: Stiffness of joint 3&apos;s limit walls; wall_stiffness[4]: Stiffness of joint 4&apos;s limit walls; wall_stiffness[5]: Stiffness of joint 5&apos;s limit walls; wall_stiffness[6]: Stiffness of joint 6&apos;s limit walls; wall_stiffness[7]: Stiffness of joint 7&apos;s limit walls; wall_stiffness[8]: Stiffness of joint 8&apos;s limit walls" causality="parameter" variability="fixed" declaredType="RotationalStiffness" unit="N.m/rad" min="1E-6" max="10000000.0" start="2000.0 200.0 2000.0 1000.0 100.0 300.0 300.0 50.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="break_torque" valueReference="17" description="break_torque[1]: Maximum torque of joint 1: its wall breaks above it; break_torque[2]: Maximum torque of joint 2: its wall breaks above it; break_torque[3]: Maximum torque of joint 3: its wall breaks above it; break_torque[4]: Maximum torque of joint 4: its wall breaks above it; break_torque[5]: Maximum torque of joint 5: its wall breaks above it; break_torque[6]: Maximum torque of joint 6: its wall breaks above it; break_torque[7]: Maximum torque of joint 7: its wall breaks above it; break_torque[8]: Maximum torque of joint 8: its wall breaks above it" causality="parameter" variability="fixed" declaredType="Torque" unit="N.m" min="1E-6" max="1000000.0" start="200.0 200.0 200.0 134.0 3.41E1 3.31E1 6.95E1 30.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="max_step" valueReference="18" description="Largest internal step: solver 1 splits a communication step into equal RK4 steps of at most this; solver 2 never steps further" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-6" max="1E-1" start="1E-3"/>
    <Enumeration name="solver" valueReference="19" description="Integrator inside doStep: rk4 (1), classical RK4 on a fixed grid of max_step (constant cost, for real time); dormand_prince (2), adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks (robust when broken joints let the leg reach stiff poses)" causality="parameter" variability="fixed" declaredType="Solver" min="1" max="2" start="1"/>
    <Float64 name="solver_tolerance" valueReference="20" description="Relative error tolerance of solver 2 per step; the absolute tolerance is 1 % of it (in rad, rad/s, N, N.m)" causality="parameter" variability="fixed" min="1E-12" max="1E-3" start="1E-8"/>
    <Float64 name="sebs.waist_anchor" valueReference="21" description="sebs.waist_anchor[1]: Elastic band&apos;s waist anchor, x in the hip base frame; sebs.waist_anchor[2]: Elastic band&apos;s waist anchor, y in the hip base frame; sebs.waist_anchor[3]: Elastic band&apos;s waist anchor, z in the hip base frame" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0 1E-1 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs.foot_anchor" valueReference="22" description="sebs.foot_anchor[1]: Elastic band&apos;s foot anchor, x in the frame of link sebs.foot_link; sebs.foot_anchor[2]: Elastic band&apos;s foot anchor, y in the frame of link sebs.foot_link; sebs.foot_anchor[3]: Elastic band&apos;s foot anchor, z in the frame of link sebs.foot_link" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0 0.0 6E-2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs.thigh_guide" valueReference="23" description="sebs.thigh_guide[1]: Elastic band&apos;s guide behind the knee on the thigh, x in the frame of link 3; sebs.thigh_guide[2]: Elastic band&apos;s guide behind the knee on the thigh, y in the frame of link 3; sebs.thigh_guide[3]: Elastic band&apos;s guide behind the knee on the thigh, z in the frame of link 3" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="2E-1 -6E-2 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs.shank_guide" valueReference="24" description="sebs.shank_guide[1]: Elastic band&apos;s guide behind the knee on the shank, x in the frame of link 4; sebs.shank_guide[2]: Elastic band&apos;s guide behind the knee on the shank, y in the frame of link 4; sebs.shank_guide[3]: Elastic band&apos;s guide behind the knee on the shank, z in the frame of link 4" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="1.5E-1 -5E-2 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs.rest_length" valueReference="25" description="Elastic band path length waist - guides - foot below which the band is slack" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="0.0" max="5.0" start="5E-1"/>
    <Float64 name="sebs.full_length" valueReference="26" description="Elastic band path length at full leg extension (commanded force reached)" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="1E-3" max="5.0" start="9.26628E-1"/>
    <Float64 name="sebs.heating_time" valueReference="27" description="SMA lag time constant while the band force rises (heating; sebs.model 1)" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-4" max="1000.0" start="5E-1"/>
    <Float64 name="sebs.cooling_time" valueReference="28" description="SMA lag time constant while the band force falls (cooling; sebs.model 1)" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-4" max="1000.0" start="4.8E0"/>
    <Float64 name="sebs.max_force" valueReference="29" description="Largest band force the SMA actuators produce (sebs.model 2: the force of fully austenitic wires)" causality="parameter" variability="fixed" declaredType="Force" unit="N" min="0.0" max="10000.0" start="150.0"/>
    <Float64 name="alas.heating_time" valueReference="30" description="ALAS SMA time constant while its torque magnitude rises (heating)" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-4" max="1000.0" start="5E-1"/>
    <Float64 name="alas.cooling_time" valueReference="31" description="ALAS SMA time constant while its torque falls (cooling)" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-4" max="1000.0" start="4.8E0"/>
    <Float64 name="alas.max_torque" valueReference="32" description="Largest ALAS torque magnitude" causality="parameter" variability="fixed" declaredType="Torque" unit="N.m" min="0.0" max="10000.0" start="10.0"/>
    <Float64 name="eapb.thigh_anchor" valueReference="33" description="eapb.thigh_anchor[1]: EAP band&apos;s proximal anchor, x in the frame of link eapb.thigh_link; eapb.thigh_anchor[2]: EAP band&apos;s proximal anchor, y in the frame of link eapb.thigh_link; eapb.thigh_anchor[3]: EAP band&apos;s proximal anchor, z in the frame of link eapb.thigh_link" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="2E-1 -6E-2 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb.shank_anchor" valueReference="34" description="eapb.shank_anchor[1]: EAP band&apos;s distal anchor, x in the frame of link eapb.shank_link; eapb.shank_anchor[2]: EAP band&apos;s distal anchor, y in the frame of link eapb.shank_link; eapb.shank_anchor[3]: EAP band&apos;s distal anchor, z in the frame of link eapb.shank_link" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-2.0" max="2.0" start="1.5E-1 -5E-2 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb.stiffness" valueReference="35" description="Stiffness of the dielectric-elastomer band: tension k (L - rest_length) at 0 V" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="1000000.0" start="500.0"/>
    <Float64 name="eapb.rest_length" valueReference="36" description="Rest length of the dielectric-elastomer band (slack below it at 0 V)" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="0.0" max="5.0" start="3.432E-1"/>
    <Float64 name="eapb.gain" valueReference="37" description="Electrostatic (Maxwell) force per squared voltage, F_M = gain V^2 = n eps0 eps_r w V^2 / z; it lowers the band&apos;s tension" causality="parameter" variability="fixed" unit="N/V2" min="1E-15" max="1.0" start="2E-6"/>
    <Float64 name="eapb.time_constant" valueReference="38" description="Time constant of the electrostatic force&apos;s first-order lag" causality="parameter" variability="fixed" declaredType="Time" unit="s" min="1E-5" max="100.0" start="5E-2"/>
    <Float64 name="eapb.max_voltage" valueReference="39" description="EAP voltage saturation" causality="parameter" variability="fixed" declaredType="Voltage" unit="V" min="1E-3" max="1000000.0" start="5000.0"/>
    <Float64 name="tau_human" valueReference="40" description="tau_human[1]: Human torque at joint 1 (hip_adduction); tau_human[2]: Human torque at joint 2 (hip_rotation); tau_human[3]: Human torque at joint 3 (hip_flexion); tau_human[4]: Human torque at joint 4 (knee_flexion); tau_human[5]: Human torque at joint 5 (ankle_adduction); tau_human[6]: Human torque at joint 6 (ankle_flexion); tau_human[7]: Human torque at joint 7 (ankle_rotation); tau_human[8]: Human torque at joint 8 (toe_flexion)" causality="input" variability="continuous" declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="band_force_command" valueReference="41" description="Commanded elastic-band force (from the CCU)" causality="input" variability="continuous" declaredType="Force" unit="N" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="alas_command" valueReference="42" description="Commanded ALAS torque on the ankle ab/adduction" causality="input" variability="continuous" declaredType="Torque" unit="N.m" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="eapb_voltage" valueReference="43" description="EAP band voltage" causality="input" variability="continuous" declaredType="Voltage" unit="V" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="f_ext" valueReference="44" description="f_ext[1]: External force on link f_ext_link, x in the hip base frame; f_ext[2]: External force on link f_ext_link, y in the hip base frame; f_ext[3]: External force on link f_ext_link, z in the hip base frame" causality="input" variability="continuous" declaredType="Force" unit="N" min="-100000.0" max="100000.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="f_ext_point" valueReference="45" description="f_ext_point[1]: Attack point of the external force, x in the frame of link f_ext_link; f_ext_point[2]: Attack point of the external force, y in the frame of link f_ext_link; f_ext_point[3]: Attack point of the external force, z in the frame of link f_ext_link" causality="input" variability="continuous" declaredType="Position" unit="m" min="-2.0" max="2.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q" valueReference="46" description="q[1]: Angle of joint 1 (hip_adduction); q[2]: Angle of joint 2 (hip_rotation); q[3]: Angle of joint 3 (hip_flexion); q[4]: Angle of joint 4 (knee_flexion); q[5]: Angle of joint 5 (ankle_adduction); q[6]: Angle of joint 6 (ankle_flexion); q[7]: Angle of joint 7 (ankle_rotation); q[8]: Angle of joint 8 (toe_flexion)" causality="output" variability="continuous" declaredType="Angle" unit="rad" displayUnit="deg">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="qd" valueReference="47" description="qd[1]: Velocity of joint 1 (hip_adduction); qd[2]: Velocity of joint 2 (hip_rotation); qd[3]: Velocity of joint 3 (hip_flexion); qd[4]: Velocity of joint 4 (knee_flexion); qd[5]: Velocity of joint 5 (ankle_adduction); qd[6]: Velocity of joint 6 (ankle_flexion); qd[7]: Velocity of joint 7 (ankle_rotation); qd[8]: Velocity of joint 8 (toe_flexion)" causality="output" variability="continuous" declaredType="AngularVelocity" derivative="46" unit="rad/s" displayUnit="deg/s">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_device" valueReference="48" description="tau_device[1]: Device torque (SEBS + ALAS + EAPB) at joint 1; tau_device[2]: Device torque (SEBS + ALAS + EAPB) at joint 2; tau_device[3]: Device torque (SEBS + ALAS + EAPB) at joint 3; tau_device[4]: Device torque (SEBS + ALAS + EAPB) at joint 4; tau_device[5]: Device torque (SEBS + ALAS + EAPB) at joint 5; tau_device[6]: Device torque (SEBS + ALAS + EAPB) at joint 6; tau_device[7]: Device torque (SEBS + ALAS + EAPB) at joint 7; tau_device[8]: Device torque (SEBS + ALAS + EAPB) at joint 8" causality="output" variability="continuous" declaredType="Torque" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_passive" valueReference="49" description="tau_passive[1]: Passive spring-damper torque at joint 1; tau_passive[2]: Passive spring-damper torque at joint 2; tau_passive[3]: Passive spring-damper torque at joint 3; tau_passive[4]: Passive spring-damper torque at joint 4; tau_passive[5]: Passive spring-damper torque at joint 5; tau_passive[6]: Passive spring-damper torque at joint 6; tau_passive[7]: Passive spring-damper torque at joint 7; tau_passive[8]: Passive spring-damper torque at joint 8" causality="output" variability="continuous" declaredType="Torque" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_wall" valueReference="50" description="tau_wall[1]: Limit-wall torque at joint 1; tau_wall[2]: Limit-wall torque at joint 2; tau_wall[3]: Limit-wall torque at joint 3; tau_wall[4]: Limit-wall torque at joint 4; tau_wall[5]: Limit-wall torque at joint 5; tau_wall[6]: Limit-wall torque at joint 6; tau_wall[7]: Limit-wall torque at joint 7; tau_wall[8]: Limit-wall torque at joint 8" causality="output" variability="continuous" declaredType="Torque" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_wall_elastic" valueReference="51" description="tau_wall_elastic[1]: Elastic part -K x of the limit-wall torque at joint 1: the wall breaks when its magnitude exceeds break_torque[1]; tau_wall_elastic[2]: Elastic part -K x of the limit-wall torque at joint 2: the wall breaks when its magnitude exceeds break_torque[2]; tau_wall_elastic[3]: Elastic part -K x of the limit-wall torque at joint 3: the wall breaks when its magnitude exceeds break_torque[3]; tau_wall_elastic[4]: Elastic part -K x of the limit-wall torque at joint 4: the wall breaks when its magnitude exceeds break_torque[4]; tau_wall_elastic[5]: Elastic part -K x of the limit-wall torque at joint 5: the wall breaks when its magnitude exceeds break_torque[5]; tau_wall_elastic[6]: Elastic part -K x of the limit-wall torque at joint 6: the wall breaks when its magnitude exceeds break_torque[6]; tau_wall_elastic[7]: Elastic part -K x of the limit-wall torque at joint 7: the wall breaks when its magnitude exceeds break_torque[7]; tau_wall_elastic[8]: Elastic part -K x of the limit-wall torque at joint 8: the wall breaks when its magnitude exceeds break_torque[8]" causality="output" variability="continuous" declaredType="Torque" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau_ext" valueReference="52" description="tau_ext[1]: Torque of the external force at joint 1; tau_ext[2]: Torque of the external force at joint 2; tau_ext[3]: Torque of the external force at joint 3; tau_ext[4]: Torque of the external force at joint 4; tau_ext[5]: Torque of the external force at joint 5; tau_ext[6]: Torque of the external force at joint 6; tau_ext[7]: Torque of the external force at joint 7; tau_ext[8]: Torque of the external force at joint 8" causality="output" variability="continuous" declaredType="Torque" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="damping" valueReference="53" description="damping[1]: Passive damping of joint 1, damping_ratio[1] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[2]: Passive damping of joint 2, damping_ratio[2] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[3]: Passive damping of joint 3, damping_ratio[3] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[4]: Passive damping of joint 4, damping_ratio[4] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[5]: Passive damping of joint 5, damping_ratio[5] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[6]: Passive damping of joint 6, damping_ratio[6] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[7]: Passive damping of joint 7, damping_ratio[7] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization; damping[8]: Passive damping of joint 8, damping_ratio[8] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization" causality="calculatedParameter" variability="fixed" declaredType="RotationalDamping" unit="N.m.s/rad">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="band_length" valueReference="54" description="Elastic band length, waist anchor to foot anchor" causality="output" variability="continuous" declaredType="Length" unit="m"/>
    <Float64 name="band_extension" valueReference="55" description="Band extension (L - rest_length) / (full_length - rest_length), in [0, 1]" causality="output" variability="continuous" unit="1"/>
    <Float64 name="band_force" valueReference="56" description="Elastic band tension force" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="sma_force" valueReference="57" description="SMA actuator force of the band: the band force at full extension" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="alas_torque" valueReference="58" description="ALAS SMA actuator state: torque on the ankle ab/adduction" causality="output" variability="continuous" declaredType="Torque" unit="N.m"/>
    <Float64 name="eapb_force" valueReference="59" description="Tension of the EAP band, max(0, stiffness (L - rest_length) - eapb_electrostatic_force)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="eapb_electrostatic_force" valueReference="60" description="EAP actuator state: electrostatic (Maxwell) force by which the voltage lowers the band&apos;s tension" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="origin" valueReference="61" description="origin[1,1]: Origin of joint frame 1, x in the hip base frame; origin[1,2]: Origin of joint frame 1, y in the hip base frame; origin[1,3]: Origin of joint frame 1, z in the hip base frame; origin[2,1]: Origin of joint frame 2, x in the hip base frame; origin[2,2]: Origin of joint frame 2, y in the hip base frame; origin[2,3]: Origin of joint frame 2, z in the hip base frame; origin[3,1]: Origin of joint frame 3, x in the hip base frame; origin[3,2]: Origin of joint frame 3, y in the hip base frame; origin[3,3]: Origin of joint frame 3, z in the hip base frame; origin[4,1]: Origin of joint frame 4, x in the hip base frame; origin[4,2]: Origin of joint frame 4, y in the hip base frame; origin[4,3]: Origin of joint frame 4, z in the hip base frame; origin[5,1]: Origin of joint frame 5, x in the hip base frame; origin[5,2]: Origin of joint frame 5, y in the hip base frame; origin[5,3]: Origin of joint frame 5, z in the hip base frame; origin[6,1]: Origin of joint frame 6, x in the hip base frame; origin[6,2]: Origin of joint frame 6, y in the hip base frame; origin[6,3]: Origin of joint frame 6, z in the hip base frame; origin[7,1]: Origin of joint frame 7, x in the hip base frame; origin[7,2]: Origin of joint frame 7, y in the hip base frame; origin[7,3]: Origin of joint frame 7, z in the hip base frame; origin[8,1]: Origin of joint frame 8, x in the hip base frame; origin[8,2]: Origin of joint frame 8, y in the hip base frame; origin[8,3]: Origin of joint frame 8, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="8"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="orientation" valueReference="62" description="orientation[1,1]: Orientation of link frame 1 in the hip base frame, unit quaternion w; orientation[1,2]: Orientation of link frame 1 in the hip base frame, unit quaternion x; orientation[1,3]: Orientation of link frame 1 in the hip base frame, unit quaternion y; orientation[1,4]: Orientation of link frame 1 in the hip base frame, unit quaternion z; orientation[2,1]: Orientation of link frame 2 in the hip base frame, unit quaternion w; orientation[2,2]: Orientation of link frame 2 in the hip base frame, unit quaternion x; orientation[2,3]: Orientation of link frame 2 in the hip base frame, unit quaternion y; orientation[2,4]: Orientation of link frame 2 in the hip base frame, unit quaternion z; orientation[3,1]: Orientation of link frame 3 in the hip base frame, unit quaternion w; orientation[3,2]: Orientation of link frame 3 in the hip base frame, unit quaternion x; orientation[3,3]: Orientation of link frame 3 in the hip base frame, unit quaternion y; orientation[3,4]: Orientation of link frame 3 in the hip base frame, unit quaternion z; orientation[4,1]: Orientation of link frame 4 in the hip base frame, unit quaternion w; orientation[4,2]: Orientation of link frame 4 in the hip base frame, unit quaternion x; orientation[4,3]: Orientation of link frame 4 in the hip base frame, unit quaternion y; orientation[4,4]: Orientation of link frame 4 in the hip base frame, unit quaternion z; orientation[5,1]: Orientation of link frame 5 in the hip base frame, unit quaternion w; orientation[5,2]: Orientation of link frame 5 in the hip base frame, unit quaternion x; orientation[5,3]: Orientation of link frame 5 in the hip base frame, unit quaternion y; orientation[5,4]: Orientation of link frame 5 in the hip base frame, unit quaternion z; orientation[6,1]: Orientation of link frame 6 in the hip base frame, unit quaternion w; orientation[6,2]: Orientation of link frame 6 in the hip base frame, unit quaternion x; orientation[6,3]: Orientation of link frame 6 in the hip base frame, unit quaternion y; orientation[6,4]: Orientation of link frame 6 in the hip base frame, unit quaternion z; orientation[7,1]: Orientation of link frame 7 in the hip base frame, unit quaternion w; orientation[7,2]: Orientation of link frame 7 in the hip base frame, unit quaternion x; orientation[7,3]: Orientation of link frame 7 in the hip base frame, unit quaternion y; orientation[7,4]: Orientation of link frame 7 in the hip base frame, unit quaternion z; orientation[8,1]: Orientation of link frame 8 in the hip base frame, unit quaternion w; orientation[8,2]: Orientation of link frame 8 in the hip base frame, unit quaternion x; orientation[8,3]: Orientation of link frame 8 in the hip base frame, unit quaternion y; orientation[8,4]: Orientation of link frame 8 in the hip base frame, unit quaternion z" causality="output" variability="continuous" unit="1">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sebs_waist" valueReference="63" description="sebs_waist[1]: Elastic band waist attachment point, x in the hip base frame; sebs_waist[2]: Elastic band waist attachment point, y in the hip base frame; sebs_waist[3]: Elastic band waist attachment point, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_foot" valueReference="64" description="sebs_foot[1]: Elastic band foot attachment point, x in the hip base frame; sebs_foot[2]: Elastic band foot attachment point, y in the hip base frame; sebs_foot[3]: Elastic band foot attachment point, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_thigh" valueReference="65" description="sebs_thigh[1]: Elastic band&apos;s thigh guide, x in the hip base frame; sebs_thigh[2]: Elastic band&apos;s thigh guide, y in the hip base frame; sebs_thigh[3]: Elastic band&apos;s thigh guide, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_shank" valueReference="66" description="sebs_shank[1]: Elastic band&apos;s shank guide, x in the hip base frame; sebs_shank[2]: Elastic band&apos;s shank guide, y in the hip base frame; sebs_shank[3]: Elastic band&apos;s shank guide, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb_thigh" valueReference="67" description="eapb_thigh[1]: EAP band proximal attachment point, x in the hip base frame; eapb_thigh[2]: EAP band proximal attachment point, y in the hip base frame; eapb_thigh[3]: EAP band proximal attachment point, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb_shank" valueReference="68" description="eapb_shank[1]: EAP band distal attachment point, x in the hip base frame; eapb_shank[2]: EAP band distal attachment point, y in the hip base frame; eapb_shank[3]: EAP band distal attachment point, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="f_ext_position" valueReference="69" description="f_ext_position[1]: Attack point of the external force, x in the hip base frame; f_ext_position[2]: Attack point of the external force, y in the hip base frame; f_ext_position[3]: Attack point of the external force, z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="E_kin" valueReference="70" description="Kinetic energy of the leg, 1/2 qd^T M(q) qd" causality="output" variability="continuous" declaredType="Energy" unit="J"/>
    <Float64 name="E_pot" valueReference="71" description="Potential energy: gravity (zero at the hip) + joint springs + wall springs + the EAP band&apos;s elastic energy" causality="output" variability="continuous" declaredType="Energy" unit="J"/>
    <Enumeration name="sebs.foot_link" valueReference="72" description="Link carrying the band&apos;s foot anchor; distal of the shank (links 5 to 8)" causality="parameter" variability="fixed" declaredType="LegLink" min="1" max="8" start="7"/>
    <Enumeration name="alas.joint" valueReference="73" description="Joint the ALAS torque acts on (ankle ab/adduction)" causality="parameter" variability="fixed" declaredType="LegJoint" min="1" max="8" start="5"/>
    <Enumeration name="eapb.thigh_link" valueReference="74" description="Link carrying the EAP band&apos;s proximal anchor" causality="parameter" variability="fixed" declaredType="LegLink" min="1" max="8" start="3"/>
    <Enumeration name="eapb.shank_link" valueReference="75" description="Link carrying the EAP band&apos;s distal anchor" causality="parameter" variability="fixed" declaredType="LegLink" min="1" max="8" start="4"/>
    <Enumeration name="f_ext_link" valueReference="76" description="Link the external force acts on; none (0): no external force" causality="input" variability="discrete" declaredType="ForceLink" min="0" max="8" start="0"/>
    <Boolean name="limits_enabled" valueReference="77" description="Range-of-motion walls active (false: no walls, nothing breaks)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="limit_active" valueReference="78" description="limit_active[1]: Joint 1 (hip_adduction) is beyond a range-of-motion limit, against its wall; limit_active[2]: Joint 2 (hip_rotation) is beyond a range-of-motion limit, against its wall; limit_active[3]: Joint 3 (hip_flexion) is beyond a range-of-motion limit, against its wall; limit_active[4]: Joint 4 (knee_flexion) is beyond a range-of-motion limit, against its wall; limit_active[5]: Joint 5 (ankle_adduction) is beyond a range-of-motion limit, against its wall; limit_active[6]: Joint 6 (ankle_flexion) is beyond a range-of-motion limit, against its wall; limit_active[7]: Joint 7 (ankle_rotation) is beyond a range-of-motion limit, against its wall; limit_active[8]: Joint 8 (toe_flexion) is beyond a range-of-motion limit, against its wall" causality="output" variability="discrete">
      <Dimension start="8"/>
    </Boolean>
    <Boolean name="broken" valueReference="79" description="broken[1]: Joint 1 (hip_adduction) is broken (its wall gave way); broken[2]: Joint 2 (hip_rotation) is broken (its wall gave way); broken[3]: Joint 3 (hip_flexion) is broken (its wall gave way); broken[4]: Joint 4 (knee_flexion) is broken (its wall gave way); broken[5]: Joint 5 (ankle_adduction) is broken (its wall gave way); broken[6]: Joint 6 (ankle_flexion) is broken (its wall gave way); broken[7]: Joint 7 (ankle_rotation) is broken (its wall gave way); broken[8]: Joint 8 (toe_flexion) is broken (its wall gave way)" causality="output" variability="discrete">
      <Dimension start="8"/>
    </Boolean>
    <Float64 name="sebs.wire_diameter" valueReference="80" description="SMA wire diameter d (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="1E-5" max="1E-2" start="2.5E-4"/>
    <Float64 name="sebs.density" valueReference="81" description="SMA wire density (sebs.model 2)" causality="parameter" variability="fixed" unit="kg/m3" min="1.0" max="100000.0" start="6450.0"/>
    <Float64 name="sebs.specific_heat" valueReference="82" description="SMA wire specific heat (sebs.model 2)" causality="parameter" variability="fixed" unit="J/(kg.K)" min="1.0" max="100000.0" start="837.0"/>
    <Float64 name="sebs.latent_heat" valueReference="83" description="Latent heat of the SMA transformation (0: none) (sebs.model 2)" causality="parameter" variability="fixed" unit="J/kg" min="0.0" max="10000000.0" start="24200.0"/>
    <Float64 name="sebs.resistivity" valueReference="84" description="SMA wire electrical resistivity (sebs.model 2)" causality="parameter" variability="fixed" unit="Ohm.m" min="1E-9" max="1E-3" start="9E-7"/>
    <Float64 name="sebs.heat_transfer" valueReference="85" description="Convective heat transfer coefficient at the SMA wire&apos;s surface (sebs.model 2)" causality="parameter" variability="fixed" unit="W/(m2.K)" min="1E-3" max="1000000.0" start="70.0"/>
    <Float64 name="sebs.ambient_temperature" valueReference="86" description="Ambient temperature of the SMA wires (also their start temperature) (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="1000.0" start="2.9315E2"/>
    <Float64 name="sebs.martensite_finish" valueReference="87" description="SMA martensite finish temperature Mf (at the rated stress) (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.1515E2"/>
    <Float64 name="sebs.martensite_start" valueReference="88" description="SMA martensite start temperature Ms (at the rated stress; Mf &lt; Ms &lt; As) (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.2515E2"/>
    <Float64 name="sebs.austenite_start" valueReference="89" description="SMA austenite start temperature As (at the rated stress; Ms &lt; As &lt; Af) (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.4115E2"/>
    <Float64 name="sebs.austenite_finish" valueReference="90" description="SMA austenite finish temperature Af (at the rated stress) (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Temperature" unit="K" displayUnit="degC" min="1.0" max="2000.0" start="3.5115E2"/>
    <Float64 name="sebs.max_current" valueReference="91" description="SMA driver current limit per wire (sebs.model 2)" causality="parameter" variability="fixed" unit="A" min="1E-6" max="1000.0" start="1.0"/>
    <Float64 name="sebs.force_band" valueReference="92" description="SMA driver: force error below the command at which it heats with its full current (sebs.model 2)" causality="parameter" variability="fixed" declaredType="Force" unit="N" min="1E-6" max="10000.0" start="10.0"/>
    <Float64 name="sma_temperature" valueReference="93" description="SEBS SMA wire temperature (sebs.model 1: sebs.ambient_temperature)" causality="output" variability="continuous" declaredType="Temperature" unit="K" displayUnit="degC"/>
    <Float64 name="sma_martensite_fraction" valueReference="94" description="SEBS SMA wire martensite fraction xi, austenite 1 - xi; sma_force = sebs.max_force (1 - xi) (sebs.model 1: the fraction that force implies)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="sma_heating_power" valueReference="95" description="SEBS SMA driver&apos;s heating power per metre of wire (sebs.model 1: 0)" causality="output" variability="continuous" unit="W/m"/>
    <Enumeration name="sebs.model" valueReference="96" description="SEBS actuator model: lag (1), first-order lag of the force (sebs.heating_time, sebs.cooling_time); phase_fraction (2), SMA wire with hysteresis: lumped thermal model, Liang-Rogers phase fraction, force = sebs.max_force times the austenite fraction, current-limited force-loop driver" causality="parameter" variability="fixed" declaredType="SebsModel" min="1" max="2" start="2"/>
    <Float64 name="der(qd)" valueReference="97" description="der(qd[1]): Acceleration of joint 1 (hip_adduction) (computed in Model Exchange; 0 in Co-Simulation); der(qd[2]): Acceleration of joint 2 (hip_rotation) (computed in Model Exchange; 0 in Co-Simulation); der(qd[3]): Acceleration of joint 3 (hip_flexion) (computed in Model Exchange; 0 in Co-Simulation); der(qd[4]): Acceleration of joint 4 (knee_flexion) (computed in Model Exchange; 0 in Co-Simulation); der(qd[5]): Acceleration of joint 5 (ankle_adduction) (computed in Model Exchange; 0 in Co-Simulation); der(qd[6]): Acceleration of joint 6 (ankle_flexion) (computed in Model Exchange; 0 in Co-Simulation); der(qd[7]): Acceleration of joint 7 (ankle_rotation) (computed in Model Exchange; 0 in Co-Simulation); der(qd[8]): Acceleration of joint 8 (toe_flexion) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous" derivative="47" unit="rad/s2">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sebs_actuator_state" valueReference="98" description="SEBS actuator state: the band&apos;s SMA force F_sma in N (sebs.model 1, lag) or the SMA wire temperature in K (sebs.model 2, phase fraction)" causality="local" variability="continuous"/>
    <Float64 name="der(sebs_actuator_state)" valueReference="99" description="Rate of the SEBS actuator state (N/s for sebs.model 1, K/s for sebs.model 2) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous" derivative="98"/>
    <Float64 name="der(alas_torque)" valueReference="100" description="Rate of the ALAS torque (its SMA lag) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous" derivative="58" unit="N.m/s"/>
    <Float64 name="der(eapb_electrostatic_force)" valueReference="101" description="Rate of the EAP band&apos;s electrostatic force (its charging lag) (computed in Model Exchange; 0 in Co-Simulation)" causality="local" variability="continuous" derivative="60" unit="N/s"/>
    <Float64 name="armature" valueReference="102" description="armature[1]: Armature of joint 1 (hip_adduction): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[2]: Armature of joint 2 (hip_rotation): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[3]: Armature of joint 3 (hip_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[4]: Armature of joint 4 (knee_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[5]: Armature of joint 5 (ankle_adduction): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[6]: Armature of joint 6 (ankle_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[7]: Armature of joint 7 (ankle_rotation): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2; armature[8]: Armature of joint 8 (toe_flexion): inertia added to its own diagonal entry M_ii of the mass matrix (as MuJoCo&apos;s joint armature); it keeps M positive-definite where the hip&apos;s or the ankle&apos;s axes line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2" causality="parameter" variability="fixed" declaredType="Inertia" unit="kg.m2" min="0.0" max="1.0" start="1E-3 1E-3 1E-3 0.0 1E-4 1E-4 1E-4 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="end_stop_lower" valueReference="103" description="end_stop_lower[1]: Lower end stop of joint 1 (hip_adduction) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[1]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[2]: Lower end stop of joint 2 (hip_rotation) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[2]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[3]: Lower end stop of joint 3 (hip_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[3]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[4]: Lower end stop of joint 4 (knee_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[4]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[5]: Lower end stop of joint 5 (ankle_adduction) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[5]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[6]: Lower end stop of joint 6 (ankle_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[6]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[7]: Lower end stop of joint 7 (ankle_rotation) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[7]. A placeholder: the range of motion widened by 20 deg; end_stop_lower[8]: Lower end stop of joint 8 (toe_flexion) once its wall has broken (bone on bone beyond the torn structures; the wall&apos;s stiffness and damping, unbreakable); &lt;= q_lower[8]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="-8.726646259971648E-1 -1.1344640137963142E0 -6.981317007977318E-1 -2.792526803190927E0 -5.235987755982988E-1 -9.599310885968813E-1 -6.981317007977318E-1 -8.726646259971648E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="end_stop_upper" valueReference="104" description="end_stop_upper[1]: Upper end stop of joint 1 (hip_adduction) once its wall has broken; &gt;= q_upper[1]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[2]: Upper end stop of joint 2 (hip_rotation) once its wall has broken; &gt;= q_upper[2]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[3]: Upper end stop of joint 3 (hip_flexion) once its wall has broken; &gt;= q_upper[3]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[4]: Upper end stop of joint 4 (knee_flexion) once its wall has broken; &gt;= q_upper[4]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[5]: Upper end stop of joint 5 (ankle_adduction) once its wall has broken; &gt;= q_upper[5]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[6]: Upper end stop of joint 6 (ankle_flexion) once its wall has broken; &gt;= q_upper[6]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[7]: Upper end stop of joint 7 (ankle_rotation) once its wall has broken; &gt;= q_upper[7]. A placeholder: the range of motion widened by 20 deg; end_stop_upper[8]: Upper end stop of joint 8 (toe_flexion) once its wall has broken; &gt;= q_upper[8]. A placeholder: the range of motion widened by 20 deg" causality="parameter" variability="fixed" declaredType="Angle" unit="rad" displayUnit="deg" min="-3.141592653589793E0" max="3.141592653589793E0" start="1.1344640137963142E0 9.599310885968813E-1 2.443460952792061E0 3.839724354387525E-1 6.108652381980153E-1 6.981317007977318E-1 5.235987755982988E-1 8.726646259971648E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="broken_damping" valueReference="105" description="broken_damping[1]: Residual damping of joint 1 (hip_adduction) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[2]: Residual damping of joint 2 (hip_rotation) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[3]: Residual damping of joint 3 (hip_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[4]: Residual damping of joint 4 (knee_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[5]: Residual damping of joint 5 (ankle_adduction) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[6]: Residual damping of joint 6 (ankle_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[7]: Residual damping of joint 7 (ankle_rotation) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder; broken_damping[8]: Residual damping of joint 8 (toe_flexion) once its wall has broken (the torn structures), tau = -broken_damping qd; a placeholder" causality="parameter" variability="fixed" declaredType="RotationalDamping" unit="N.m.s/rad" min="0.0" max="10000.0" start="1E-1 1E-1 1E-1 1E-1 1E-1 1E-1 1E-1 1E-1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="break_time" valueReference="106" description="break_time[1]: When joint 1 (hip_adduction) broke; 0 while broken[1] is false; break_time[2]: When joint 2 (hip_rotation) broke; 0 while broken[2] is false; break_time[3]: When joint 3 (hip_flexion) broke; 0 while broken[3] is false; break_time[4]: When joint 4 (knee_flexion) broke; 0 while broken[4] is false; break_time[5]: When joint 5 (ankle_adduction) broke; 0 while broken[5] is false; break_time[6]: When joint 6 (ankle_flexion) broke; 0 while broken[6] is false; break_time[7]: When joint 7 (ankle_rotation) broke; 0 while broken[7] is false; break_time[8]: When joint 8 (toe_flexion) broke; 0 while broken[8] is false" causality="output" variability="continuous" declaredType="Time" unit="s">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="terminate_on_break" valueReference="107" description="End the simulation at the first break: the step ends there with the outputs at the break and asks the master to stop (FMI 2.0 Co-Simulation: fmi2Discard with fmi2Terminated = true; FMI 3.0: terminateSimulation; Model Exchange: the event update&apos;s terminateSimulation). false: a broken joint goes on, held by its end stops" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="alas.lever_arm" valueReference="108" description="Lever arm of each of the two ALAS cuffs: the distance between the two pads by which a cuff carries the ALAS torque onto its segment as a couple (pad force |alas_torque| / alas.lever_arm). A placeholder: 0.1 m, plausible 0.05..0.15 m" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="1E-2" max="5E-1" start="1E-1"/>
    <Float64 name="sebs_waist_anchor_force" valueReference="109" description="sebs_waist_anchor_force[1]: Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), x in the hip base frame; sebs_waist_anchor_force[2]: Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), y in the hip base frame; sebs_waist_anchor_force[3]: Force of the leg device on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_waist_anchor_force_magnitude" valueReference="110" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s waist anchor (on the pelvis; point sebs_waist)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="sebs_thigh_guide_force" valueReference="111" description="sebs_thigh_guide_force[1]: Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), x in the hip base frame; sebs_thigh_guide_force[2]: Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), y in the hip base frame; sebs_thigh_guide_force[3]: Force of the leg device on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_thigh_guide_force_magnitude" valueReference="112" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s thigh guide (the band on either side; point sebs_thigh)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="sebs_shank_guide_force" valueReference="113" description="sebs_shank_guide_force[1]: Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), x in the hip base frame; sebs_shank_guide_force[2]: Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), y in the hip base frame; sebs_shank_guide_force[3]: Force of the leg device on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_shank_guide_force_magnitude" valueReference="114" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s shank guide (the band on either side; point sebs_shank)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="sebs_foot_anchor_force" valueReference="115" description="sebs_foot_anchor_force[1]: Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), x in the hip base frame; sebs_foot_anchor_force[2]: Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), y in the hip base frame; sebs_foot_anchor_force[3]: Force of the leg device on the leg at the elastic band&apos;s foot anchor (point sebs_foot), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sebs_foot_anchor_force_magnitude" valueReference="116" description="Magnitude of the leg device&apos;s force on the leg at the elastic band&apos;s foot anchor (point sebs_foot)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="eapb_thigh_anchor_force" valueReference="117" description="eapb_thigh_anchor_force[1]: Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), x in the hip base frame; eapb_thigh_anchor_force[2]: Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), y in the hip base frame; eapb_thigh_anchor_force[3]: Force of the leg device on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb_thigh_anchor_force_magnitude" valueReference="118" description="Magnitude of the leg device&apos;s force on the leg at the EAP band&apos;s proximal anchor (point eapb_thigh)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="eapb_shank_anchor_force" valueReference="119" description="eapb_shank_anchor_force[1]: Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), x in the hip base frame; eapb_shank_anchor_force[2]: Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), y in the hip base frame; eapb_shank_anchor_force[3]: Force of the leg device on the leg at the EAP band&apos;s distal anchor (point eapb_shank), z in the hip base frame" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eapb_shank_anchor_force_magnitude" valueReference="120" description="Magnitude of the leg device&apos;s force on the leg at the EAP band&apos;s distal anchor (point eapb_shank)" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="alas_shank_cuff" valueReference="121" description="alas_shank_cuff[1,1]: Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame; alas_shank_cuff[1,2]: Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame; alas_shank_cuff[1,3]: Pad 1 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame; alas_shank_cuff[2,1]: Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame; alas_shank_cuff[2,2]: Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame; alas_shank_cuff[2,3]: Pad 2 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="alas_shank_cuff_force" valueReference="122" description="alas_shank_cuff_force[1,1]: Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_shank_cuff_force[1,2]: Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_shank_cuff_force[1,3]: Force of the leg device on the leg at pad 1 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_shank_cuff_force[2,1]: Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), x in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_shank_cuff_force[2,2]: Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), y in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_shank_cuff_force[2,3]: Force of the leg device on the leg at pad 2 of the ALAS cuff proximal of alas.joint (on the shank), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="alas_shank_cuff_force_magnitude" valueReference="123" description="Magnitude of the leg device&apos;s force on the leg at each pad of the ALAS cuff proximal of alas.joint (on the shank), |alas_torque| / alas.lever_arm" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Float64 name="alas_foot_cuff" valueReference="124" description="alas_foot_cuff[1,1]: Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame; alas_foot_cuff[1,2]: Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame; alas_foot_cuff[1,3]: Pad 1 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame; alas_foot_cuff[2,1]: Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame; alas_foot_cuff[2,2]: Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame; alas_foot_cuff[2,3]: Pad 2 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame" causality="output" variability="continuous" declaredType="Position" unit="m">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="alas_foot_cuff_force" valueReference="125" description="alas_foot_cuff_force[1,1]: Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_foot_cuff_force[1,2]: Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_foot_cuff_force[1,3]: Force of the leg device on the leg at pad 1 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_foot_cuff_force[2,1]: Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), x in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_foot_cuff_force[2,2]: Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), y in the hip base frame (the two pads&apos; forces are opposite: a couple); alas_foot_cuff_force[2,3]: Force of the leg device on the leg at pad 2 of the ALAS cuff distal of alas.joint (on the foot side), z in the hip base frame (the two pads&apos; forces are opposite: a couple)" causality="output" variability="continuous" declaredType="Force" unit="N">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="alas_foot_cuff_force_magnitude" valueReference="126" description="Magnitude of the leg device&apos;s force on the leg at each pad of the ALAS cuff distal of alas.joint (on the foot side), |alas_torque| / alas.lever_arm" causality="output" variability="continuous" declaredType="Force" unit="N"/>
    <Enumeration name="parameter_set" valueReference="127" description="Parameter set: anatomical (1), the shipped defaults; paper_fit (2): The band routing and the toe&apos;s stiffness fitted to the paper&apos;s outcomes (Fig. 8&apos;s steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N) within the placeholders&apos; plausible ranges (scripts/studies/placeholders.toml) by scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source of every value: that fit. Values: sebs.foot_anchor[3] = 0.09, sebs.full_length = 1.074496, sebs.shank_guide[1] = 0.25, sebs.shank_guide[2] = -0.08, sebs.thigh_guide[1] = 0.1, sebs.thigh_guide[2] = -0.09, sebs.waist_anchor[2] = 0.2, stiffness[8] = 15. With paper_fit, a covered parameter still at its anatomical start value takes the fitted value; one set to any other value keeps it" causality="parameter" variability="fixed" declaredType="ParameterSet" min="1" max="2" start="1"/>
    <Float64 name="body_height" valueReference="128" description="Body height (stature), used with scaling = from_body; default 1.524 m, the paper&apos;s subject as de Leva&apos;s regression reads Table I (least squares); allowed: every stature of ANSUR II (1.409-1.993 m) with a margin" causality="parameter" variability="fixed" declaredType="Length" unit="m" min="1.4E0" max="2.1E0" start="1.524E0"/>
    <Float64 name="body_mass" valueReference="129" description="Body mass, used with scaling = from_body; default 74.7 kg, the paper&apos;s subject as de Leva&apos;s regression reads Table II (least squares); allowed: every body mass of ANSUR II (35.8-144.2 kg) with a margin" causality="parameter" variability="fixed" declaredType="Mass" unit="kg" min="35.0" max="150.0" start="7.47E1"/>
    <Enumeration name="scaling" valueReference="130" description="Where the segments come from: explicit (1), their parameters dh_a, mass, com, inertia (Tables I and II); from_body (2), body_height and body_mass by de Leva (1996, J. Biomech. 29:1223, Table 4, men): thigh, shank, foot and toes, with the band&apos;s and the EAP band&apos;s attachment points and path lengths and the ALAS cuffs&apos; lever arm scaled with their segments. derived.* shows the values used" causality="parameter" variability="fixed" declaredType="Scaling" min="1" max="2" start="1"/>
    <Float64 name="derived.dh_a" valueReference="131" description="derived.dh_a[1]: Modified-DH length a_(i-1) before joint 1 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[2]: Modified-DH length a_(i-1) before joint 2 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[3]: Modified-DH length a_(i-1) before joint 3 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[4]: Modified-DH length a_(i-1) before joint 4 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[5]: Modified-DH length a_(i-1) before joint 5 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[6]: Modified-DH length a_(i-1) before joint 6 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[7]: Modified-DH length a_(i-1) before joint 7 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.dh_a[8]: Modified-DH length a_(i-1) before joint 8 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="derived.mass" valueReference="132" description="derived.mass[1]: Mass of link 1 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[2]: Mass of link 2 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[3]: Mass of link 3 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[4]: Mass of link 4 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[5]: Mass of link 5 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[6]: Mass of link 6 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[7]: Mass of link 7 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.mass[8]: Mass of link 8 as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Mass" unit="kg">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="derived.com" valueReference="133" description="derived.com[1,1]: Centre of gravity of link 1, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[1,2]: Centre of gravity of link 1, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[1,3]: Centre of gravity of link 1, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[2,1]: Centre of gravity of link 2, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[2,2]: Centre of gravity of link 2, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[2,3]: Centre of gravity of link 2, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[3,1]: Centre of gravity of link 3, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[3,2]: Centre of gravity of link 3, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[3,3]: Centre of gravity of link 3, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[4,1]: Centre of gravity of link 4, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[4,2]: Centre of gravity of link 4, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[4,3]: Centre of gravity of link 4, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[5,1]: Centre of gravity of link 5, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[5,2]: Centre of gravity of link 5, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[5,3]: Centre of gravity of link 5, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[6,1]: Centre of gravity of link 6, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[6,2]: Centre of gravity of link 6, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[6,3]: Centre of gravity of link 6, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[7,1]: Centre of gravity of link 7, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[7,2]: Centre of gravity of link 7, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[7,3]: Centre of gravity of link 7, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[8,1]: Centre of gravity of link 8, x in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[8,2]: Centre of gravity of link 8, y in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.com[8,3]: Centre of gravity of link 8, z in the link frame as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m">
      <Dimension start="8"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.inertia" valueReference="134" description="derived.inertia[1,1]: Principal moment of inertia of link 1 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[1,2]: Principal moment of inertia of link 1 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[1,3]: Principal moment of inertia of link 1 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[2,1]: Principal moment of inertia of link 2 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[2,2]: Principal moment of inertia of link 2 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[2,3]: Principal moment of inertia of link 2 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[3,1]: Principal moment of inertia of link 3 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[3,2]: Principal moment of inertia of link 3 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[3,3]: Principal moment of inertia of link 3 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[4,1]: Principal moment of inertia of link 4 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[4,2]: Principal moment of inertia of link 4 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[4,3]: Principal moment of inertia of link 4 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[5,1]: Principal moment of inertia of link 5 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[5,2]: Principal moment of inertia of link 5 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[5,3]: Principal moment of inertia of link 5 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[6,1]: Principal moment of inertia of link 6 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[6,2]: Principal moment of inertia of link 6 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[6,3]: Principal moment of inertia of link 6 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[7,1]: Principal moment of inertia of link 7 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[7,2]: Principal moment of inertia of link 7 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[7,3]: Principal moment of inertia of link 7 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[8,1]: Principal moment of inertia of link 8 about its centre of gravity, link-frame x axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[8,2]: Principal moment of inertia of link 8 about its centre of gravity, link-frame y axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.inertia[8,3]: Principal moment of inertia of link 8 about its centre of gravity, link-frame z axis as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Inertia" unit="kg.m2">
      <Dimension start="8"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.sebs.waist_anchor" valueReference="135" description="derived.sebs.waist_anchor[1]: Elastic band&apos;s waist anchor in the hip base frame, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.waist_anchor[2]: Elastic band&apos;s waist anchor in the hip base frame, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.waist_anchor[3]: Elastic band&apos;s waist anchor in the hip base frame, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.sebs.thigh_guide" valueReference="136" description="derived.sebs.thigh_guide[1]: Elastic band&apos;s thigh guide in the frame of link 3, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.thigh_guide[2]: Elastic band&apos;s thigh guide in the frame of link 3, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.thigh_guide[3]: Elastic band&apos;s thigh guide in the frame of link 3, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.sebs.shank_guide" valueReference="137" description="derived.sebs.shank_guide[1]: Elastic band&apos;s shank guide in the frame of link 4, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.shank_guide[2]: Elastic band&apos;s shank guide in the frame of link 4, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.shank_guide[3]: Elastic band&apos;s shank guide in the frame of link 4, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.sebs.foot_anchor" valueReference="138" description="derived.sebs.foot_anchor[1]: Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.foot_anchor[2]: Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.sebs.foot_anchor[3]: Elastic band&apos;s foot anchor in the frame of link sebs.foot_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.sebs.rest_length" valueReference="139" description="Elastic band&apos;s rest length as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m"/>
    <Float64 name="derived.sebs.full_length" valueReference="140" description="Elastic band&apos;s path length at full extension as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m"/>
    <Float64 name="derived.eapb.thigh_anchor" valueReference="141" description="derived.eapb.thigh_anchor[1]: EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.eapb.thigh_anchor[2]: EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.eapb.thigh_anchor[3]: EAP band&apos;s proximal anchor in the frame of link eapb.thigh_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.eapb.shank_anchor" valueReference="142" description="derived.eapb.shank_anchor[1]: EAP band&apos;s distal anchor in the frame of link eapb.shank_link, x as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.eapb.shank_anchor[2]: EAP band&apos;s distal anchor in the frame of link eapb.shank_link, y as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body; derived.eapb.shank_anchor[3]: EAP band&apos;s distal anchor in the frame of link eapb.shank_link, z as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Position" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="derived.eapb.rest_length" valueReference="143" description="EAP band&apos;s rest length as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m"/>
    <Float64 name="derived.alas.lever_arm" valueReference="144" description="ALAS cuffs&apos; lever arm as the model uses it: the parameter with scaling = explicit, from body_height and body_mass with from_body" causality="calculatedParameter" variability="fixed" declaredType="Length" unit="m"/>
    <Float64 name="event_indicator" valueReference="145" description="The event indicators: an event happens where one changes sign (fmi3GetEventIndicators; computed in Model Exchange, 0 in Co-Simulation)" causality="local" variability="continuous">
      <Dimension start="24"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="46" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="47" dependencies="47" dependenciesKind="dependent"/>
    <Output valueReference="48" dependencies="46 58 60 98" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="46 47" dependenciesKind="dependent dependent"/>
    <Output valueReference="50" dependencies="46 47" dependenciesKind="dependent dependent"/>
    <Output valueReference="51" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="52" dependencies="44 45 46 76" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="55" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="56" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="57" dependencies="98" dependenciesKind="dependent"/>
    <Output valueReference="58" dependencies="58" dependenciesKind="dependent"/>
    <Output valueReference="59" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="60" dependencies="60" dependenciesKind="dependent"/>
    <Output valueReference="61" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="62" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="63" dependencies="" dependenciesKind=""/>
    <Output valueReference="64" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="65" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="66" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="67" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="68" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="69" dependencies="45 46 76" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="70" dependencies="46 47" dependenciesKind="dependent dependent"/>
    <Output valueReference="71" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="78" dependencies="46 47 58 60 98"/>
    <Output valueReference="79" dependencies="46 47 58 60 98"/>
    <Output valueReference="93" dependencies="98" dependenciesKind="dependent"/>
    <Output valueReference="94" dependencies="98" dependenciesKind="dependent"/>
    <Output valueReference="95" dependencies="41 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="106" dependencies="" dependenciesKind=""/>
    <Output valueReference="109" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="110" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="111" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="112" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="113" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="114" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="115" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="116" dependencies="46 98" dependenciesKind="dependent dependent"/>
    <Output valueReference="117" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="118" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="119" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="120" dependencies="46 60" dependenciesKind="dependent dependent"/>
    <Output valueReference="121" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="122" dependencies="46 58" dependenciesKind="dependent dependent"/>
    <Output valueReference="123" dependencies="58" dependenciesKind="dependent"/>
    <Output valueReference="124" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="125" dependencies="46 58" dependenciesKind="dependent dependent"/>
    <Output valueReference="126" dependencies="58" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="47" dependencies="47" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="97" dependencies="40 44 45 46 47 58 60 76 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="99" dependencies="41 98" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="100" dependencies="42 58" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="101" dependencies="43 60" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <EventIndicator valueReference="145"/>
  </ModelStructure>
</fmiModelDescription>
