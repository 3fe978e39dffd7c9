<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gen3Plant" guid="{143f1aa1-dd09-5473-a9ee-492bd42b1db9}" description="Kinova Gen3 7-DOF arm: rigid-body forward dynamics (modified DH), error-controlled substeps, linearly implicit with stiff friction (co-simulation) or continuous states q, qd (model exchange), optional payload and friction mismatch" generationTool="eapf-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Gen3Plant" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Gen3Plant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="tau[1]" valueReference="1" description="Joint torques, held constant over a step, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tau[2]" valueReference="2" description="Joint torques, held constant over a step, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tau[3]" valueReference="3" description="Joint torques, held constant over a step, joint 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="tau[4]" valueReference="4" description="Joint torques, held constant over a step, joint 4" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="tau[5]" valueReference="5" description="Joint torques, held constant over a step, joint 5" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tau[6]" valueReference="6" description="Joint torques, held constant over a step, joint 6" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="tau[7]" valueReference="7" description="Joint torques, held constant over a step, joint 7" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="q[1]" valueReference="8" description="Joint angles, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="q[2]" valueReference="9" description="Joint angles, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="q[3]" valueReference="10" description="Joint angles, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="q[4]" valueReference="11" description="Joint angles, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q[5]" valueReference="12" description="Joint angles, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="q[6]" valueReference="13" description="Joint angles, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="q[7]" valueReference="14" description="Joint angles, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="qd[1]" valueReference="15" description="Joint angular velocities, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="qd[2]" valueReference="16" description="Joint angular velocities, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="qd[3]" valueReference="17" description="Joint angular velocities, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="qd[4]" valueReference="18" description="Joint angular velocities, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="qd[5]" valueReference="19" description="Joint angular velocities, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="qd[6]" valueReference="20" description="Joint angular velocities, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="qd[7]" valueReference="21" description="Joint angular velocities, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ee_position[1]" valueReference="22" description="End-effector position, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ee_position[2]" valueReference="23" description="End-effector position, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ee_position[3]" valueReference="24" description="End-effector position, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ee_velocity[1]" valueReference="25" description="End-effector linear velocity, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ee_velocity[2]" valueReference="26" description="End-effector linear velocity, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ee_velocity[3]" valueReference="27" description="End-effector linear velocity, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="der(q[1])" valueReference="28" description="Time derivative of q (= qd), joint 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="9"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="der(q[2])" valueReference="29" description="Time derivative of q (= qd), joint 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="10"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="der(q[3])" valueReference="30" description="Time derivative of q (= qd), joint 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="11"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="der(q[4])" valueReference="31" description="Time derivative of q (= qd), joint 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="12"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="der(q[5])" valueReference="32" description="Time derivative of q (= qd), joint 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="13"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="der(q[6])" valueReference="33" description="Time derivative of q (= qd), joint 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="14"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="der(q[7])" valueReference="34" description="Time derivative of q (= qd), joint 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="15"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="der(qd[1])" valueReference="35" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="16"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="der(qd[2])" valueReference="36" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="17"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(qd[3])" valueReference="37" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="18"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(qd[4])" valueReference="38" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="19"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="der(qd[5])" valueReference="39" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="20"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="der(qd[6])" valueReference="40" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="21"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="der(qd[7])" valueReference="41" description="Time derivative of qd: forward dynamics under tau and the friction torque, joint 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="22"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="q0[1]" valueReference="42" description="Initial joint angles, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="q0[2]" valueReference="43" description="Initial joint angles, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.24" max="2.24" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q0[3]" valueReference="44" description="Initial joint angles, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="q0[4]" valueReference="45" description="Initial joint angles, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.57" max="2.57" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q0[5]" valueReference="46" description="Initial joint angles, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="q0[6]" valueReference="47" description="Initial joint angles, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.09" max="2.09" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q0[7]" valueReference="48" description="Initial joint angles, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="qd0[1]" valueReference="49" description="Initial joint angular velocities, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="qd0[2]" valueReference="50" description="Initial joint angular velocities, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="qd0[3]" valueReference="51" description="Initial joint angular velocities, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="qd0[4]" valueReference="52" description="Initial joint angular velocities, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="qd0[5]" valueReference="53" description="Initial joint angular velocities, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="qd0[6]" valueReference="54" description="Initial joint angular velocities, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="qd0[7]" valueReference="55" description="Initial joint angular velocities, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="payload_mass" valueReference="56" description="Point-mass payload at the end effector (model mismatch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="payload_com[1]" valueReference="57" description="Payload centre of mass in the end-effector frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="payload_com[2]" valueReference="58" description="Payload centre of mass in the end-effector frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="payload_com[3]" valueReference="59" description="Payload centre of mass in the end-effector frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="viscous_friction[1]" valueReference="60" description="Viscous friction (torque -b*qd), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="viscous_friction[2]" valueReference="61" description="Viscous friction (torque -b*qd), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="viscous_friction[3]" valueReference="62" description="Viscous friction (torque -b*qd), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="viscous_friction[4]" valueReference="63" description="Viscous friction (torque -b*qd), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="viscous_friction[5]" valueReference="64" description="Viscous friction (torque -b*qd), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="viscous_friction[6]" valueReference="65" description="Viscous friction (torque -b*qd), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="viscous_friction[7]" valueReference="66" description="Viscous friction (torque -b*qd), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="coulomb_friction[1]" valueReference="67" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="coulomb_friction[2]" valueReference="68" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="coulomb_friction[3]" valueReference="69" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="coulomb_friction[4]" valueReference="70" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="coulomb_friction[5]" valueReference="71" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="coulomb_friction[6]" valueReference="72" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="coulomb_friction[7]" valueReference="73" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="coulomb_velocity" valueReference="74" description="Velocity scale smoothing the Coulomb friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-6" max="10" start="0.01"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="max_step" valueReference="75" description="Largest internal step; a communication step h starts with ceil(h/max_step) equal substeps, at most 1e6 (a longer doStep is refused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="integrator" valueReference="76" description="0: error-controlled substeps (RK4 with an error estimate; Rosenbrock ROS34PW2, linearly implicit, when friction is stiff); 1: fixed-step RK4, ceil(h/max_step) equal substeps, refuses stiff friction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="tolerance" valueReference="77" description="Local error tolerance per substep (integrator 0), relative and absolute" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="payload_inertia[1]" valueReference="78" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="payload_inertia[2]" valueReference="79" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="payload_inertia[3]" valueReference="80" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="payload_inertia[4]" valueReference="81" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="payload_inertia[5]" valueReference="82" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="payload_inertia[6]" valueReference="83" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="29" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="30" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="31" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="32" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="33" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="34" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="35" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
