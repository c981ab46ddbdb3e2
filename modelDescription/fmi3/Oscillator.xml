<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{0954e63d-a256-b411-286e-d6005d6ddc0d}" description="Damped mass-spring oscillator (test model of the stamas-fmu export layer)" author="stamas-fmu developers" version="0.2.0" generationTool="stamas-fmu fmi3 0.2.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Oscillator" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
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
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Position" quantity="Position" unit="m"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="Energy" quantity="Energy" unit="J"/>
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
    <Float64 name="mass" valueReference="1" description="Mass m" causality="parameter" variability="fixed" declaredType="Mass" unit="kg" min="1E-6" max="1000000.0" start="1.0"/>
    <Float64 name="stiffness" valueReference="2" description="Spring stiffness k" causality="parameter" variability="tunable" unit="N/m" min="0.0" max="1000000000.0" start="10.0"/>
    <Float64 name="damping" valueReference="3" description="Damping coefficient d" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1000000.0" start="5E-1"/>
    <Float64 name="x_start" valueReference="4" description="Initial position" causality="parameter" variability="fixed" declaredType="Position" unit="m" min="-1000.0" max="1000.0" start="1.0"/>
    <Float64 name="v_start" valueReference="5" description="Initial velocity" causality="parameter" variability="fixed" unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="force" valueReference="6" description="External force F" causality="input" variability="continuous" declaredType="Force" unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="x" valueReference="7" description="Position" causality="output" variability="continuous" declaredType="Position" unit="m"/>
    <Float64 name="v" valueReference="8" description="Velocity" causality="output" variability="continuous" derivative="7" unit="m/s"/>
    <Float64 name="energy" valueReference="9" description="Kinetic plus spring energy" causality="output" variability="continuous" declaredType="Energy" unit="J"/>
    <Int32 name="substeps" valueReference="10" description="RK4 substeps per communication step" causality="parameter" variability="fixed" min="1" max="1000" start="10"/>
    <Int32 name="steps" valueReference="11" description="Number of communication steps taken" causality="output" variability="discrete"/>
    <Boolean name="brake" valueReference="12" description="Multiplies the damping by 10 while true" causality="input" variability="discrete" start="false"/>
    <Boolean name="moving" valueReference="13" description="|v| &gt; 1e-6 m/s" causality="output" variability="discrete"/>
    <String name="label" valueReference="14" description="A free-form label (exercises fmi2String)" causality="parameter" variability="fixed">
      <Start value="oscillator"/>
    </String>
    <Float64 name="der(v)" valueReference="15" description="Acceleration dv/dt = (-k x - d v + F) / m (Model Exchange state derivative)" causality="local" variability="continuous" derivative="8" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="7" dependenciesKind="dependent"/>
    <Output valueReference="8" dependencies="8" dependenciesKind="dependent"/>
    <Output valueReference="9" dependencies="7 8" dependenciesKind="dependent dependent"/>
    <Output valueReference="11" dependencies="7 8"/>
    <Output valueReference="13" dependencies="7 8"/>
    <ContinuousStateDerivative valueReference="8" dependencies="8" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="15" dependencies="6 7 8 12" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="15"/>
  </ModelStructure>
</fmiModelDescription>
