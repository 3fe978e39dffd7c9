<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Gen3Plant" instantiationToken="{9c97379c-2f86-50cb-8f9d-758f1e3c59b5}" description="Kinova Gen3 7-DOF arm: rigid-body forward dynamics (modified DH), error-controlled substeps, linearly implicit with stiff friction (co-simulation) or continuous states q, qd (model exchange), optional payload and friction mismatch" generationTool="eapf-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Gen3Plant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Gen3Plant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls and mode changes (verbose)"/>
    <Category name="logStatusWarning" description="Model warnings: planning failures after which the model keeps answering"/>
    <Category name="logStatusDiscard" description="Calls that return Discard"/>
    <Category name="logStatusError" description="Calls that return Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="tau" valueReference="1" description="Joint torques, held constant over a step" causality="input" variability="continuous" unit="N.m" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q" valueReference="8" description="Joint angles" causality="output" variability="continuous" initial="calculated" unit="rad" nominal="1">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qd" valueReference="15" description="Joint angular velocities" causality="output" variability="continuous" initial="calculated" unit="rad/s" nominal="1">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="ee_position" valueReference="22" description="End-effector position, base frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee_velocity" valueReference="25" description="End-effector linear velocity, base frame" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="der(q)" valueReference="28" description="Time derivative of q (= qd)" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="8">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="der(qd)" valueReference="35" description="Time derivative of qd: forward dynamics under tau and the friction torque" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="15">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q0[1]" valueReference="42" description="Initial joint angles, joint 1" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[2]" valueReference="43" description="Initial joint angles, joint 2" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.24" max="2.24" start="0"/>
    <Float64 name="q0[3]" valueReference="44" description="Initial joint angles, joint 3" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[4]" valueReference="45" description="Initial joint angles, joint 4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.57" max="2.57" start="0"/>
    <Float64 name="q0[5]" valueReference="46" description="Initial joint angles, joint 5" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[6]" valueReference="47" description="Initial joint angles, joint 6" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.09" max="2.09" start="0"/>
    <Float64 name="q0[7]" valueReference="48" description="Initial joint angles, joint 7" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="qd0" valueReference="49" description="Initial joint angular velocities" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-10" max="10" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="payload_mass" valueReference="56" description="Point-mass payload at the end effector (model mismatch)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="20" start="0"/>
    <Float64 name="payload_com" valueReference="57" description="Payload centre of mass in the end-effector frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1" max="1" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="viscous_friction" valueReference="60" description="Viscous friction (torque -b*qd)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" max="100" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="coulomb_friction" valueReference="67" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity))" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" max="50" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="coulomb_velocity" valueReference="74" description="Velocity scale smoothing the Coulomb friction" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-6" max="10" start="0.01"/>
    <Float64 name="max_step" valueReference="75" description="Largest internal step; a communication step h starts with ceil(h/max_step) equal substeps, at most 1e6 (a longer doStep is refused)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Int32 name="integrator" valueReference="76" description="0: error-controlled substeps (RK4 with an error estimate; Rosenbrock ROS34PW2, linearly implicit, when friction is stiff); 1: fixed-step RK4, ceil(h/max_step) equal substeps, refuses stiff friction" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="tolerance" valueReference="77" description="Local error tolerance per substep (integrator 0), relative and absolute" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.01" start="1e-6"/>
    <Float64 name="payload_inertia[1]" valueReference="78" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[2]" valueReference="79" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[3]" valueReference="80" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[4]" valueReference="81" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="payload_inertia[5]" valueReference="82" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="payload_inertia[6]" valueReference="83" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <ContinuousStateDerivative valueReference="28" dependencies="15"/>
    <ContinuousStateDerivative valueReference="35" dependencies="1 8 15"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="35"/>
  </ModelStructure>
</fmiModelDescription>
