<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{bb88a7ab-e50a-5145-256d-fcb000ebd79d}" description="Damped mass-spring oscillator (test model of the stamas-fmu export layer)" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi2 0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Oscillator" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Position">
      <Real quantity="Position" unit="m"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Energy">
      <Real quantity="Energy" unit="J"/>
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
    <ScalarVariable name="mass" valueReference="0" description="Mass m" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="1E-6" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="stiffness" valueReference="1" description="Spring stiffness k" causality="parameter" variability="tunable">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="damping" valueReference="2" description="Damping coefficient d" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="5E-1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x_start" valueReference="3" description="Initial position" causality="parameter" variability="fixed">
      <Real declaredType="Position" unit="m" min="-1000.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="v_start" valueReference="4" description="Initial velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="force" valueReference="5" description="External force F" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="x" valueReference="6" description="Position" causality="output" variability="continuous">
      <Real declaredType="Position" unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v" valueReference="7" description="Velocity" causality="output" variability="continuous">
      <Real unit="m/s" derivative="7"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="energy" valueReference="8" description="Kinetic plus spring energy" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="substeps" valueReference="0" description="RK4 substeps per communication step" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="10"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="steps" valueReference="1" description="Number of communication steps taken" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="brake" valueReference="0" description="Multiplies the damping by 10 while true" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="moving" valueReference="1" description="|v| &gt; 1e-6 m/s" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="label" valueReference="0" description="A free-form label (exercises fmi2String)" causality="parameter" variability="fixed">
      <String start="oscillator"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="der(v)" valueReference="9" description="Acceleration dv/dt = (-k x - d v + F) / m (Model Exchange state derivative)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="8"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="9" dependencies="7 8" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="7 8"/>
      <Unknown index="13" dependencies="7 8"/>
    </Outputs>
    <Derivatives>
      <Unknown index="8" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="6 7 8 12" dependenciesKind="dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="11"/>
      <Unknown index="13"/>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
