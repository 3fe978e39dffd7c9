<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gen3ClosedLoop" guid="{65657ec3-84d6-52aa-b054-b19d6e284638}" description="Kinova Gen3 under E-APF planning and computed-torque control in one block: controller (Gen3Controller) and plant (Gen3Plant) at a fixed control period" generationTool="eapf-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Gen3ClosedLoop" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="rad.s">
      <BaseUnit s="1" rad="1"/>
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
  <DefaultExperiment startTime="0" stopTime="7" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="obstacle1_position[1]" valueReference="1" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="obstacle1_position[2]" valueReference="2" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.7"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="obstacle1_position[3]" valueReference="3" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.9"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="obstacle1_velocity[1]" valueReference="4" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="obstacle1_velocity[2]" valueReference="5" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="obstacle1_velocity[3]" valueReference="6" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="obstacle2_position[1]" valueReference="7" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="obstacle2_position[2]" valueReference="8" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.3"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="obstacle2_position[3]" valueReference="9" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="obstacle2_velocity[1]" valueReference="10" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="obstacle2_velocity[2]" valueReference="11" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="obstacle2_velocity[3]" valueReference="12" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="obstacle3_position[1]" valueReference="13" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="-0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="obstacle3_position[2]" valueReference="14" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="obstacle3_position[3]" valueReference="15" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="1.1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="obstacle3_velocity[1]" valueReference="16" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="obstacle3_velocity[2]" valueReference="17" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="obstacle3_velocity[3]" valueReference="18" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="obstacle4_position[1]" valueReference="19" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="obstacle4_position[2]" valueReference="20" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="obstacle4_position[3]" valueReference="21" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="-10"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="obstacle4_velocity[1]" valueReference="22" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="obstacle4_velocity[2]" valueReference="23" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="obstacle4_velocity[3]" valueReference="24" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="obstacle5_position[1]" valueReference="25" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="obstacle5_position[2]" valueReference="26" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="obstacle5_position[3]" valueReference="27" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="obstacle5_velocity[1]" valueReference="28" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="obstacle5_velocity[2]" valueReference="29" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="obstacle5_velocity[3]" valueReference="30" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tau[1]" valueReference="31" description="Commanded joint torques (computed torque), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="tau[2]" valueReference="32" description="Commanded joint torques (computed torque), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tau[3]" valueReference="33" description="Commanded joint torques (computed torque), joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="tau[4]" valueReference="34" description="Commanded joint torques (computed torque), joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="tau[5]" valueReference="35" description="Commanded joint torques (computed torque), joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="tau[6]" valueReference="36" description="Commanded joint torques (computed torque), joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tau[7]" valueReference="37" description="Commanded joint torques (computed torque), joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="q_d[1]" valueReference="38" description="Reference joint angles, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="q_d[2]" valueReference="39" description="Reference joint angles, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="q_d[3]" valueReference="40" description="Reference joint angles, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="q_d[4]" valueReference="41" description="Reference joint angles, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="q_d[5]" valueReference="42" description="Reference joint angles, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="q_d[6]" valueReference="43" description="Reference joint angles, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q_d[7]" valueReference="44" description="Reference joint angles, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="qd_d[1]" valueReference="45" description="Reference joint angular velocities, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="qd_d[2]" valueReference="46" description="Reference joint angular velocities, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="qd_d[3]" valueReference="47" description="Reference joint angular velocities, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="qd_d[4]" valueReference="48" description="Reference joint angular velocities, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="qd_d[5]" valueReference="49" description="Reference joint angular velocities, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="qd_d[6]" valueReference="50" description="Reference joint angular velocities, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="qd_d[7]" valueReference="51" description="Reference joint angular velocities, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="qdd_d[1]" valueReference="52" description="Reference joint angular accelerations, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="qdd_d[2]" valueReference="53" description="Reference joint angular accelerations, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="qdd_d[3]" valueReference="54" description="Reference joint angular accelerations, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="qdd_d[4]" valueReference="55" description="Reference joint angular accelerations, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="qdd_d[5]" valueReference="56" description="Reference joint angular accelerations, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="qdd_d[6]" valueReference="57" description="Reference joint angular accelerations, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="qdd_d[7]" valueReference="58" description="Reference joint angular accelerations, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ee_position[1]" valueReference="59" description="Measured end-effector position, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="ee_position[2]" valueReference="60" description="Measured end-effector position, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="ee_position[3]" valueReference="61" description="Measured end-effector position, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="ee_velocity[1]" valueReference="62" description="Measured end-effector linear velocity, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="ee_velocity[2]" valueReference="63" description="Measured end-effector linear velocity, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="ee_velocity[3]" valueReference="64" description="Measured end-effector linear velocity, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="goal_distance" valueReference="65" description="End-effector distance to the goal pose&apos;s end effector" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="goal_speed" valueReference="66" description="End-effector speed relative to the (static) goal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="obstacle_distance" valueReference="67" description="End-effector distance to the closest obstacle&apos;s surface (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="obstacle_speed" valueReference="68" description="End-effector speed relative to the closest obstacle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="min_clearance" valueReference="69" description="Minimum whole-arm clearance (Gen3 capsules) to the obstacles (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="goal_error" valueReference="70" description="max_i |q_i - q_goal_i|" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="T_f" valueReference="71" description="Trajectory duration (plan-then-track; 0 if planning failed) or time the reactive planner reached the goal (0 until then)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="closest_obstacle" valueReference="72" description="Slot (1-4) of the obstacle closest to the end effector, 0 = none" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="status" valueReference="73" description="0 planning, 1 tracking, 2 reached, 3 stalled (holding), 4 error (holding)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="saturated" valueReference="74" description="Bit i-1 set when joint i&apos;s torque was clamped at its effort limit" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="q_goal[1]" valueReference="75" description="Goal joint angles, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="q_goal[2]" valueReference="76" description="Goal joint angles, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.24" max="2.24" start="-0.8"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="q_goal[3]" valueReference="77" description="Goal joint angles, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.5"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="q_goal[4]" valueReference="78" description="Goal joint angles, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.57" max="2.57" start="-0.9"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="q_goal[5]" valueReference="79" description="Goal joint angles, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.6"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="q_goal[6]" valueReference="80" description="Goal joint angles, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.09" max="2.09" start="0.3"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="q_goal[7]" valueReference="81" description="Goal joint angles, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-0.4"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="mode" valueReference="82" description="0 plan-then-track (plan + optimise at initialisation, then track), 1 reactive (one planner step per planner_dt)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="gamma" valueReference="83" description="E-APF velocity scaling factor (paper Table I: 0.8); 0 = classic APF" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.999" start="0.8"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="k_a" valueReference="84" description="Attractive gain (paper Table I: 5; at most 10 so that gamma*k_a &lt; 10, as the paper&apos;s velocity sign requires)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10" start="5"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="k_r" valueReference="85" description="Repulsive gain, N.m^2 (paper Table I: 10; project default 0.02, see eapf_core::field::PROJECT_K_R)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10000" start="0.02"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="rho_o" valueReference="86" description="Obstacle influence distance (paper Table I: 0.4 m; at least 0.01 m, above the 5 mm distance floor of the repulsive force)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10" start="0.4"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="goal_factor" valueReference="87" description="Ge &amp; Cui goal-distance factor on the repulsive potential" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="escape" valueReference="88" description="Random-walk local-minimum escape" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="scheme" valueReference="89" description="Planner integration scheme: 0 second-order virtual mass (default), 1 first-order (the field commands the joint velocity or step; first_order_* apply)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="velocity_sign" valueReference="90" description="Sign of the E-APF velocity terms: 0 the scheme&apos;s preset, 1 the paper&apos;s printed sign (m_v = 1 + gamma k_a), 2 the consistent sign (m_v = 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="first_order_command" valueReference="91" description="First order: 0 joint velocity = force / m_v, 1 normalised joint step of first_order_step rad per tick" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="first_order_step" valueReference="92" description="First order, normalised step: joint step length per planner tick" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="first_order_braking" valueReference="93" description="First order, normalised step: braking distance (rad, or m with end-effector attraction); the step shrinks within it" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="first_order_attraction" valueReference="94" description="First order: 0 joint attraction, 1 end effector attracted to the goal&apos;s end-effector position" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="first_order_attractive_term" valueReference="95" description="First order: the attractive velocity term gamma k_a dv_e on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="first_order_repulsive_term" valueReference="96" description="First order: the repulsive velocity term on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="first_order_difference" valueReference="97" description="First order: dv differenced 0 per tick, 1 per second" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="kp" valueReference="98" description="Computed-torque proportional gain (paper: 49 E-APF, 25 APF)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" max="10000" start="49"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="kd" valueReference="99" description="Computed-torque derivative gain (paper: 11.2 E-APF, 10 APF)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="11.2"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="saturate" valueReference="100" description="Clamp torques at the Gen3 effort limits (39 N.m joints 1-4, 9 N.m joints 5-7)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="velocity_limit[1]" valueReference="101" description="Trajectory velocity limit (paper: 10 rad/s), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="velocity_limit[2]" valueReference="102" description="Trajectory velocity limit (paper: 10 rad/s), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="velocity_limit[3]" valueReference="103" description="Trajectory velocity limit (paper: 10 rad/s), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="velocity_limit[4]" valueReference="104" description="Trajectory velocity limit (paper: 10 rad/s), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="velocity_limit[5]" valueReference="105" description="Trajectory velocity limit (paper: 10 rad/s), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="velocity_limit[6]" valueReference="106" description="Trajectory velocity limit (paper: 10 rad/s), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="velocity_limit[7]" valueReference="107" description="Trajectory velocity limit (paper: 10 rad/s), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="acceleration_limit[1]" valueReference="108" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="acceleration_limit[2]" valueReference="109" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="acceleration_limit[3]" valueReference="110" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="acceleration_limit[4]" valueReference="111" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="acceleration_limit[5]" valueReference="112" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="acceleration_limit[6]" valueReference="113" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="acceleration_limit[7]" valueReference="114" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="lambda" valueReference="115" description="Time weight of the optimiser: cost = jerk integral + lambda T_f" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000000" start="100"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="goal_tolerance" valueReference="116" description="status = reached when max_i |q_i - q_goal_i| is below this after T_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="obstacles_from_inputs" valueReference="117" description="Obstacle positions and velocities from the obstacle inputs; otherwise position0 + velocity0 t" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="planner_dt" valueReference="118" description="Reactive mode: planner step; a communication step h takes ceil(h/planner_dt) planner steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="resync_threshold" valueReference="119" description="Reactive mode: the planner restarts from the measured state when they differ by more than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="model_payload_mass" valueReference="120" description="Payload mass the controller&apos;s model assumes (computed torque compensates it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="model_payload_com[1]" valueReference="121" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="model_payload_com[2]" valueReference="122" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="model_payload_com[3]" valueReference="123" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="model_payload_inertia[1]" valueReference="124" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="model_payload_inertia[2]" valueReference="125" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="model_payload_inertia[3]" valueReference="126" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="model_payload_inertia[4]" valueReference="127" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="model_payload_inertia[5]" valueReference="128" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="model_payload_inertia[6]" valueReference="129" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="integral_action" valueReference="130" description="Computed torque with integral action and anti-windup (off: the paper&apos;s PD law)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="ki" valueReference="131" description="Integral gain (stable with an exact model when ki &lt; kd kp; start kp kd / 20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0" max="100000" start="27.439999999999998"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="integral_limit" valueReference="132" description="Anti-windup bound on the integral of the joint error per joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s" min="1e-9" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="obstacle1_kind" valueReference="133" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="obstacle1_exempt_capsules" valueReference="134" description="Obstacle 1: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="obstacle1_radius" valueReference="135" description="Obstacle 1 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.075"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="obstacle1_half_length" valueReference="136" description="Obstacle 1 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.075"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="obstacle1_half_extents[1]" valueReference="137" description="Obstacle 1 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="obstacle1_half_extents[2]" valueReference="138" description="Obstacle 1 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="obstacle1_half_extents[3]" valueReference="139" description="Obstacle 1 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="obstacle1_position0[1]" valueReference="140" description="Obstacle 1 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="obstacle1_position0[2]" valueReference="141" description="Obstacle 1 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.7"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="obstacle1_position0[3]" valueReference="142" description="Obstacle 1 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.9"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="obstacle1_orientation0[1]" valueReference="143" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="obstacle1_orientation0[2]" valueReference="144" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="obstacle1_orientation0[3]" valueReference="145" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="obstacle1_velocity0[1]" valueReference="146" description="Obstacle 1 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="obstacle1_velocity0[2]" valueReference="147" description="Obstacle 1 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="obstacle1_velocity0[3]" valueReference="148" description="Obstacle 1 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="obstacle2_kind" valueReference="149" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="obstacle2_exempt_capsules" valueReference="150" description="Obstacle 2: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="obstacle2_radius" valueReference="151" description="Obstacle 2 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="obstacle2_half_length" valueReference="152" description="Obstacle 2 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="obstacle2_half_extents[1]" valueReference="153" description="Obstacle 2 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="obstacle2_half_extents[2]" valueReference="154" description="Obstacle 2 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="obstacle2_half_extents[3]" valueReference="155" description="Obstacle 2 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="obstacle2_position0[1]" valueReference="156" description="Obstacle 2 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="obstacle2_position0[2]" valueReference="157" description="Obstacle 2 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.3"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="obstacle2_position0[3]" valueReference="158" description="Obstacle 2 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="obstacle2_orientation0[1]" valueReference="159" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="obstacle2_orientation0[2]" valueReference="160" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="obstacle2_orientation0[3]" valueReference="161" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="obstacle2_velocity0[1]" valueReference="162" description="Obstacle 2 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="obstacle2_velocity0[2]" valueReference="163" description="Obstacle 2 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="obstacle2_velocity0[3]" valueReference="164" description="Obstacle 2 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="obstacle3_kind" valueReference="165" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="obstacle3_exempt_capsules" valueReference="166" description="Obstacle 3: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="obstacle3_radius" valueReference="167" description="Obstacle 3 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="obstacle3_half_length" valueReference="168" description="Obstacle 3 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="obstacle3_half_extents[1]" valueReference="169" description="Obstacle 3 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="obstacle3_half_extents[2]" valueReference="170" description="Obstacle 3 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="obstacle3_half_extents[3]" valueReference="171" description="Obstacle 3 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="obstacle3_position0[1]" valueReference="172" description="Obstacle 3 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="-0.3"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="obstacle3_position0[2]" valueReference="173" description="Obstacle 3 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="obstacle3_position0[3]" valueReference="174" description="Obstacle 3 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="1.1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="obstacle3_orientation0[1]" valueReference="175" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="obstacle3_orientation0[2]" valueReference="176" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="obstacle3_orientation0[3]" valueReference="177" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="obstacle3_velocity0[1]" valueReference="178" description="Obstacle 3 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="obstacle3_velocity0[2]" valueReference="179" description="Obstacle 3 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="obstacle3_velocity0[3]" valueReference="180" description="Obstacle 3 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="obstacle4_kind" valueReference="181" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="obstacle4_exempt_capsules" valueReference="182" description="Obstacle 4: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="obstacle4_radius" valueReference="183" description="Obstacle 4 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="obstacle4_half_length" valueReference="184" description="Obstacle 4 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="obstacle4_half_extents[1]" valueReference="185" description="Obstacle 4 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="obstacle4_half_extents[2]" valueReference="186" description="Obstacle 4 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="obstacle4_half_extents[3]" valueReference="187" description="Obstacle 4 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="obstacle4_position0[1]" valueReference="188" description="Obstacle 4 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="obstacle4_position0[2]" valueReference="189" description="Obstacle 4 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="obstacle4_position0[3]" valueReference="190" description="Obstacle 4 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="-10"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="obstacle4_orientation0[1]" valueReference="191" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="obstacle4_orientation0[2]" valueReference="192" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="obstacle4_orientation0[3]" valueReference="193" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="obstacle4_velocity0[1]" valueReference="194" description="Obstacle 4 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="obstacle4_velocity0[2]" valueReference="195" description="Obstacle 4 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="obstacle4_velocity0[3]" valueReference="196" description="Obstacle 4 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="obstacle5_kind" valueReference="197" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="5"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="obstacle5_exempt_capsules" valueReference="198" description="Obstacle 5: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="3"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="obstacle5_radius" valueReference="199" description="Obstacle 5 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="obstacle5_half_length" valueReference="200" description="Obstacle 5 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="obstacle5_half_extents[1]" valueReference="201" description="Obstacle 5 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="obstacle5_half_extents[2]" valueReference="202" description="Obstacle 5 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="obstacle5_half_extents[3]" valueReference="203" description="Obstacle 5 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="obstacle5_position0[1]" valueReference="204" description="Obstacle 5 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="obstacle5_position0[2]" valueReference="205" description="Obstacle 5 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="obstacle5_position0[3]" valueReference="206" description="Obstacle 5 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="obstacle5_orientation0[1]" valueReference="207" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="obstacle5_orientation0[2]" valueReference="208" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="obstacle5_orientation0[3]" valueReference="209" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="obstacle5_velocity0[1]" valueReference="210" description="Obstacle 5 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="obstacle5_velocity0[2]" valueReference="211" description="Obstacle 5 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="obstacle5_velocity0[3]" valueReference="212" description="Obstacle 5 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="q[1]" valueReference="213" description="Joint angles, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="q[2]" valueReference="214" description="Joint angles, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="q[3]" valueReference="215" description="Joint angles, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="q[4]" valueReference="216" description="Joint angles, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="q[5]" valueReference="217" description="Joint angles, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="q[6]" valueReference="218" description="Joint angles, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="q[7]" valueReference="219" description="Joint angles, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="qd[1]" valueReference="220" description="Joint angular velocities, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="qd[2]" valueReference="221" description="Joint angular velocities, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="qd[3]" valueReference="222" description="Joint angular velocities, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="qd[4]" valueReference="223" description="Joint angular velocities, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="qd[5]" valueReference="224" description="Joint angular velocities, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="qd[6]" valueReference="225" description="Joint angular velocities, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="qd[7]" valueReference="226" description="Joint angular velocities, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="q0[1]" valueReference="227" description="Initial joint angles, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="q0[2]" valueReference="228" description="Initial joint angles, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.24" max="2.24" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="q0[3]" valueReference="229" description="Initial joint angles, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="q0[4]" valueReference="230" description="Initial joint angles, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.57" max="2.57" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="q0[5]" valueReference="231" description="Initial joint angles, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="q0[6]" valueReference="232" description="Initial joint angles, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.09" max="2.09" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="q0[7]" valueReference="233" description="Initial joint angles, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="qd0[1]" valueReference="234" description="Initial joint angular velocities, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="qd0[2]" valueReference="235" description="Initial joint angular velocities, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="qd0[3]" valueReference="236" description="Initial joint angular velocities, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="qd0[4]" valueReference="237" description="Initial joint angular velocities, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="qd0[5]" valueReference="238" description="Initial joint angular velocities, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="qd0[6]" valueReference="239" description="Initial joint angular velocities, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="qd0[7]" valueReference="240" description="Initial joint angular velocities, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="payload_mass" valueReference="241" description="Point-mass payload at the end effector (model mismatch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="payload_com[1]" valueReference="242" description="Payload centre of mass in the end-effector frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="payload_com[2]" valueReference="243" description="Payload centre of mass in the end-effector frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="payload_com[3]" valueReference="244" description="Payload centre of mass in the end-effector frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="viscous_friction[1]" valueReference="245" description="Viscous friction (torque -b*qd), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="viscous_friction[2]" valueReference="246" description="Viscous friction (torque -b*qd), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="viscous_friction[3]" valueReference="247" description="Viscous friction (torque -b*qd), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="viscous_friction[4]" valueReference="248" description="Viscous friction (torque -b*qd), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="viscous_friction[5]" valueReference="249" description="Viscous friction (torque -b*qd), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="viscous_friction[6]" valueReference="250" description="Viscous friction (torque -b*qd), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="viscous_friction[7]" valueReference="251" description="Viscous friction (torque -b*qd), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="coulomb_friction[1]" valueReference="252" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="coulomb_friction[2]" valueReference="253" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="coulomb_friction[3]" valueReference="254" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="coulomb_friction[4]" valueReference="255" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="coulomb_friction[5]" valueReference="256" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="coulomb_friction[6]" valueReference="257" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="coulomb_friction[7]" valueReference="258" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity)), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="coulomb_velocity" valueReference="259" description="Velocity scale smoothing the Coulomb friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1e-6" max="10" start="0.01"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="max_step" valueReference="260" description="Largest internal step; a communication step h starts with ceil(h/max_step) equal substeps, at most 1e6 (a longer doStep is refused)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="integrator" valueReference="261" description="0: error-controlled substeps (RK4 with an error estimate; Rosenbrock ROS34PW2, linearly implicit, when friction is stiff); 1: fixed-step RK4, ceil(h/max_step) equal substeps, refuses stiff friction" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="tolerance" valueReference="262" description="Local error tolerance per substep (integrator 0), relative and absolute" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="payload_inertia[1]" valueReference="263" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="payload_inertia[2]" valueReference="264" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="payload_inertia[3]" valueReference="265" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="payload_inertia[4]" valueReference="266" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="payload_inertia[5]" valueReference="267" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="payload_inertia[6]" valueReference="268" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="control_period" valueReference="269" description="Control tick; a communication step h takes ceil(h/control_period) ticks of h/n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="69" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="70" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="75" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="214"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
