<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gen3Controller" guid="{ec357e2c-1ba1-57c1-8ce6-5cc954269332}" description="E-APF whole-arm planner (plan-then-track with a minimum-jerk time-optimal trajectory, or reactive) and computed-torque controller for the Kinova Gen3" generationTool="eapf-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Gen3Controller" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"/>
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
    <ScalarVariable name="q[1]" valueReference="1" description="Measured joint angles, joint 1" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="q[2]" valueReference="2" description="Measured joint angles, joint 2" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="q[3]" valueReference="3" description="Measured joint angles, joint 3" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q[4]" valueReference="4" description="Measured joint angles, joint 4" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="q[5]" valueReference="5" description="Measured joint angles, joint 5" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="q[6]" valueReference="6" description="Measured joint angles, joint 6" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="q[7]" valueReference="7" description="Measured joint angles, joint 7" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="qd[1]" valueReference="8" description="Measured joint angular velocities, joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="qd[2]" valueReference="9" description="Measured joint angular velocities, joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="qd[3]" valueReference="10" description="Measured joint angular velocities, joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="qd[4]" valueReference="11" description="Measured joint angular velocities, joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="qd[5]" valueReference="12" description="Measured joint angular velocities, joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="qd[6]" valueReference="13" description="Measured joint angular velocities, joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="qd[7]" valueReference="14" description="Measured joint angular velocities, joint 7" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="obstacle1_position[1]" valueReference="15" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="obstacle1_position[2]" valueReference="16" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.7"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="obstacle1_position[3]" valueReference="17" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.9"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="obstacle1_velocity[1]" valueReference="18" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="obstacle1_velocity[2]" valueReference="19" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="obstacle1_velocity[3]" valueReference="20" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="obstacle2_position[1]" valueReference="21" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="obstacle2_position[2]" valueReference="22" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.3"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="obstacle2_position[3]" valueReference="23" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="obstacle2_velocity[1]" valueReference="24" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="obstacle2_velocity[2]" valueReference="25" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="obstacle2_velocity[3]" valueReference="26" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="obstacle3_position[1]" valueReference="27" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="-0.3"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="obstacle3_position[2]" valueReference="28" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="obstacle3_position[3]" valueReference="29" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="1.1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="obstacle3_velocity[1]" valueReference="30" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="obstacle3_velocity[2]" valueReference="31" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="obstacle3_velocity[3]" valueReference="32" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="obstacle4_position[1]" valueReference="33" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="obstacle4_position[2]" valueReference="34" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="obstacle4_position[3]" valueReference="35" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="-10"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="obstacle4_velocity[1]" valueReference="36" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="obstacle4_velocity[2]" valueReference="37" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="obstacle4_velocity[3]" valueReference="38" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="obstacle5_position[1]" valueReference="39" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="obstacle5_position[2]" valueReference="40" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="obstacle5_position[3]" valueReference="41" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="obstacle5_velocity[1]" valueReference="42" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, x" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="obstacle5_velocity[2]" valueReference="43" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, y" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="obstacle5_velocity[3]" valueReference="44" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs, z" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="tau[1]" valueReference="45" description="Commanded joint torques (computed torque), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="tau[2]" valueReference="46" description="Commanded joint torques (computed torque), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="tau[3]" valueReference="47" description="Commanded joint torques (computed torque), joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tau[4]" valueReference="48" description="Commanded joint torques (computed torque), joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tau[5]" valueReference="49" description="Commanded joint torques (computed torque), joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tau[6]" valueReference="50" description="Commanded joint torques (computed torque), joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tau[7]" valueReference="51" description="Commanded joint torques (computed torque), joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="q_d[1]" valueReference="52" description="Reference joint angles, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="q_d[2]" valueReference="53" description="Reference joint angles, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="q_d[3]" valueReference="54" description="Reference joint angles, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="q_d[4]" valueReference="55" description="Reference joint angles, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q_d[5]" valueReference="56" description="Reference joint angles, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="q_d[6]" valueReference="57" description="Reference joint angles, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q_d[7]" valueReference="58" description="Reference joint angles, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="qd_d[1]" valueReference="59" description="Reference joint angular velocities, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="qd_d[2]" valueReference="60" description="Reference joint angular velocities, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="qd_d[3]" valueReference="61" description="Reference joint angular velocities, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="qd_d[4]" valueReference="62" description="Reference joint angular velocities, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="qd_d[5]" valueReference="63" description="Reference joint angular velocities, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="qd_d[6]" valueReference="64" description="Reference joint angular velocities, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="qd_d[7]" valueReference="65" description="Reference joint angular velocities, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="qdd_d[1]" valueReference="66" description="Reference joint angular accelerations, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="qdd_d[2]" valueReference="67" description="Reference joint angular accelerations, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="qdd_d[3]" valueReference="68" description="Reference joint angular accelerations, joint 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="qdd_d[4]" valueReference="69" description="Reference joint angular accelerations, joint 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="qdd_d[5]" valueReference="70" description="Reference joint angular accelerations, joint 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="qdd_d[6]" valueReference="71" description="Reference joint angular accelerations, joint 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="qdd_d[7]" valueReference="72" description="Reference joint angular accelerations, joint 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="ee_position[1]" valueReference="73" description="Measured end-effector position, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="ee_position[2]" valueReference="74" description="Measured end-effector position, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="ee_position[3]" valueReference="75" description="Measured end-effector position, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="ee_velocity[1]" valueReference="76" description="Measured end-effector linear velocity, base frame, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="ee_velocity[2]" valueReference="77" description="Measured end-effector linear velocity, base frame, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="ee_velocity[3]" valueReference="78" description="Measured end-effector linear velocity, base frame, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="goal_distance" valueReference="79" description="End-effector distance to the goal pose&apos;s end effector" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="goal_speed" valueReference="80" description="End-effector speed relative to the (static) goal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="obstacle_distance" valueReference="81" description="End-effector distance to the closest obstacle&apos;s surface (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="obstacle_speed" valueReference="82" description="End-effector speed relative to the closest obstacle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="min_clearance" valueReference="83" description="Minimum whole-arm clearance (Gen3 capsules) to the obstacles (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="goal_error" valueReference="84" description="max_i |q_i - q_goal_i|" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="T_f" valueReference="85" description="Trajectory duration (plan-then-track; 0 if planning failed) or time the reactive planner reached the goal (0 until then)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="closest_obstacle" valueReference="86" description="Slot (1-4) of the obstacle closest to the end effector, 0 = none" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="status" valueReference="87" description="0 planning, 1 tracking, 2 reached, 3 stalled (holding), 4 error (holding)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="saturated" valueReference="88" description="Bit i-1 set when joint i&apos;s torque was clamped at its effort limit" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="q_goal[1]" valueReference="89" description="Goal joint angles, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="q_goal[2]" valueReference="90" description="Goal joint angles, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.24" max="2.24" start="-0.8"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="q_goal[3]" valueReference="91" description="Goal joint angles, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.5"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="q_goal[4]" valueReference="92" description="Goal joint angles, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.57" max="2.57" start="-0.9"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="q_goal[5]" valueReference="93" description="Goal joint angles, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.6"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="q_goal[6]" valueReference="94" description="Goal joint angles, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.09" max="2.09" start="0.3"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="q_goal[7]" valueReference="95" description="Goal joint angles, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-0.4"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="mode" valueReference="96" description="0 plan-then-track (plan + optimise at initialisation, then track), 1 reactive (one planner step per planner_dt)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="plan_from_q0" valueReference="97" description="Plan from plan_q0 instead of the measured q at initialisation" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="plan_q0[1]" valueReference="98" description="Start joint angles when plan_from_q0, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="plan_q0[2]" valueReference="99" description="Start joint angles when plan_from_q0, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.24" max="2.24" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="plan_q0[3]" valueReference="100" description="Start joint angles when plan_from_q0, joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="plan_q0[4]" valueReference="101" description="Start joint angles when plan_from_q0, joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.57" max="2.57" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="plan_q0[5]" valueReference="102" description="Start joint angles when plan_from_q0, joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="plan_q0[6]" valueReference="103" description="Start joint angles when plan_from_q0, joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-2.09" max="2.09" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="plan_q0[7]" valueReference="104" description="Start joint angles when plan_from_q0, joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="gamma" valueReference="105" description="E-APF velocity scaling factor (paper Table I: 0.8); 0 = classic APF" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.999" start="0.8"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="k_a" valueReference="106" description="Attractive gain (paper Table I: 5; at most 10 so that gamma*k_a &lt; 10, as the paper&apos;s velocity sign requires)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10" start="5"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="k_r" valueReference="107" description="Repulsive gain, N.m^2 (paper Table I: 10; project default 0.02, see eapf_core::field::PROJECT_K_R)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10000" start="0.02"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="rho_o" valueReference="108" description="Obstacle influence distance (paper Table I: 0.4 m; at least 0.01 m, above the 5 mm distance floor of the repulsive force)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10" start="0.4"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="goal_factor" valueReference="109" description="Ge &amp; Cui goal-distance factor on the repulsive potential" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="escape" valueReference="110" description="Random-walk local-minimum escape" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="scheme" valueReference="111" description="Planner integration scheme: 0 second-order virtual mass (default), 1 first-order (the field commands the joint velocity or step; first_order_* apply)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="velocity_sign" valueReference="112" description="Sign of the E-APF velocity terms: 0 the scheme&apos;s preset, 1 the paper&apos;s printed sign (m_v = 1 + gamma k_a), 2 the consistent sign (m_v = 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="first_order_command" valueReference="113" description="First order: 0 joint velocity = force / m_v, 1 normalised joint step of first_order_step rad per tick" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="first_order_step" valueReference="114" description="First order, normalised step: joint step length per planner tick" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="first_order_braking" valueReference="115" description="First order, normalised step: braking distance (rad, or m with end-effector attraction); the step shrinks within it" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="first_order_attraction" valueReference="116" description="First order: 0 joint attraction, 1 end effector attracted to the goal&apos;s end-effector position" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="first_order_attractive_term" valueReference="117" description="First order: the attractive velocity term gamma k_a dv_e on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="first_order_repulsive_term" valueReference="118" description="First order: the repulsive velocity term on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="first_order_difference" valueReference="119" description="First order: dv differenced 0 per tick, 1 per second" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="kp" valueReference="120" description="Computed-torque proportional gain (paper: 49 E-APF, 25 APF)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0" max="10000" start="49"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="kd" valueReference="121" description="Computed-torque derivative gain (paper: 11.2 E-APF, 10 APF)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="11.2"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="saturate" valueReference="122" description="Clamp torques at the Gen3 effort limits (39 N.m joints 1-4, 9 N.m joints 5-7)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="velocity_limit[1]" valueReference="123" description="Trajectory velocity limit (paper: 10 rad/s), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="velocity_limit[2]" valueReference="124" description="Trajectory velocity limit (paper: 10 rad/s), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="velocity_limit[3]" valueReference="125" description="Trajectory velocity limit (paper: 10 rad/s), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="velocity_limit[4]" valueReference="126" description="Trajectory velocity limit (paper: 10 rad/s), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="velocity_limit[5]" valueReference="127" description="Trajectory velocity limit (paper: 10 rad/s), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="velocity_limit[6]" valueReference="128" description="Trajectory velocity limit (paper: 10 rad/s), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="velocity_limit[7]" valueReference="129" description="Trajectory velocity limit (paper: 10 rad/s), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="100" start="10"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="acceleration_limit[1]" valueReference="130" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="acceleration_limit[2]" valueReference="131" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="acceleration_limit[3]" valueReference="132" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="acceleration_limit[4]" valueReference="133" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="acceleration_limit[5]" valueReference="134" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="acceleration_limit[6]" valueReference="135" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="acceleration_limit[7]" valueReference="136" description="Trajectory acceleration limit (paper: 50 rad/s^2), joint 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.001" max="10000" start="50"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="lambda" valueReference="137" description="Time weight of the optimiser: cost = jerk integral + lambda T_f" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000000" start="100"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="goal_tolerance" valueReference="138" description="status = reached when max_i |q_i - q_goal_i| is below this after T_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="obstacles_from_inputs" valueReference="139" description="Obstacle positions and velocities from the obstacle inputs; otherwise position0 + velocity0 t" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="planner_dt" valueReference="140" description="Reactive mode: planner step; a communication step h takes ceil(h/planner_dt) planner steps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="resync_threshold" valueReference="141" description="Reactive mode: the planner restarts from the measured state when they differ by more than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="model_payload_mass" valueReference="142" description="Payload mass the controller&apos;s model assumes (computed torque compensates it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="20" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="model_payload_com[1]" valueReference="143" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="model_payload_com[2]" valueReference="144" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="model_payload_com[3]" valueReference="145" description="Centre of mass of the controller model&apos;s payload in the end-effector frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="model_payload_inertia[1]" valueReference="146" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="model_payload_inertia[2]" valueReference="147" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="model_payload_inertia[3]" valueReference="148" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="model_payload_inertia[4]" valueReference="149" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="model_payload_inertia[5]" valueReference="150" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="model_payload_inertia[6]" valueReference="151" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="integral_action" valueReference="152" description="Computed torque with integral action and anti-windup (off: the paper&apos;s PD law)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="ki" valueReference="153" description="Integral gain (stable with an exact model when ki &lt; kd kp; start kp kd / 20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0" max="100000" start="27.439999999999998"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="integral_limit" valueReference="154" description="Anti-windup bound on the integral of the joint error per joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s" min="1e-9" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="obstacle1_kind" valueReference="155" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="2"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="obstacle1_exempt_capsules" valueReference="156" description="Obstacle 1: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="obstacle1_radius" valueReference="157" description="Obstacle 1 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.075"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="obstacle1_half_length" valueReference="158" description="Obstacle 1 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.075"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="obstacle1_half_extents[1]" valueReference="159" description="Obstacle 1 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="obstacle1_half_extents[2]" valueReference="160" description="Obstacle 1 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="obstacle1_half_extents[3]" valueReference="161" description="Obstacle 1 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="obstacle1_position0[1]" valueReference="162" description="Obstacle 1 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="obstacle1_position0[2]" valueReference="163" description="Obstacle 1 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.7"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="obstacle1_position0[3]" valueReference="164" description="Obstacle 1 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.9"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="obstacle1_orientation0[1]" valueReference="165" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="obstacle1_orientation0[2]" valueReference="166" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="obstacle1_orientation0[3]" valueReference="167" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="obstacle1_velocity0[1]" valueReference="168" description="Obstacle 1 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="obstacle1_velocity0[2]" valueReference="169" description="Obstacle 1 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="obstacle1_velocity0[3]" valueReference="170" description="Obstacle 1 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="obstacle2_kind" valueReference="171" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="obstacle2_exempt_capsules" valueReference="172" description="Obstacle 2: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="obstacle2_radius" valueReference="173" description="Obstacle 2 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="obstacle2_half_length" valueReference="174" description="Obstacle 2 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="obstacle2_half_extents[1]" valueReference="175" description="Obstacle 2 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="obstacle2_half_extents[2]" valueReference="176" description="Obstacle 2 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="obstacle2_half_extents[3]" valueReference="177" description="Obstacle 2 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="obstacle2_position0[1]" valueReference="178" description="Obstacle 2 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="obstacle2_position0[2]" valueReference="179" description="Obstacle 2 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.3"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="obstacle2_position0[3]" valueReference="180" description="Obstacle 2 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="obstacle2_orientation0[1]" valueReference="181" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="obstacle2_orientation0[2]" valueReference="182" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="obstacle2_orientation0[3]" valueReference="183" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="obstacle2_velocity0[1]" valueReference="184" description="Obstacle 2 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="obstacle2_velocity0[2]" valueReference="185" description="Obstacle 2 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="obstacle2_velocity0[3]" valueReference="186" description="Obstacle 2 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="obstacle3_kind" valueReference="187" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="obstacle3_exempt_capsules" valueReference="188" description="Obstacle 3: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="obstacle3_radius" valueReference="189" description="Obstacle 3 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="obstacle3_half_length" valueReference="190" description="Obstacle 3 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="obstacle3_half_extents[1]" valueReference="191" description="Obstacle 3 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="obstacle3_half_extents[2]" valueReference="192" description="Obstacle 3 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="obstacle3_half_extents[3]" valueReference="193" description="Obstacle 3 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="obstacle3_position0[1]" valueReference="194" description="Obstacle 3 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="-0.3"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="obstacle3_position0[2]" valueReference="195" description="Obstacle 3 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0.1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="obstacle3_position0[3]" valueReference="196" description="Obstacle 3 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="1.1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="obstacle3_orientation0[1]" valueReference="197" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="obstacle3_orientation0[2]" valueReference="198" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="obstacle3_orientation0[3]" valueReference="199" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="obstacle3_velocity0[1]" valueReference="200" description="Obstacle 3 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="obstacle3_velocity0[2]" valueReference="201" description="Obstacle 3 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="obstacle3_velocity0[3]" valueReference="202" description="Obstacle 3 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="obstacle4_kind" valueReference="203" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="obstacle4_exempt_capsules" valueReference="204" description="Obstacle 4: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="obstacle4_radius" valueReference="205" description="Obstacle 4 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="obstacle4_half_length" valueReference="206" description="Obstacle 4 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="obstacle4_half_extents[1]" valueReference="207" description="Obstacle 4 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="obstacle4_half_extents[2]" valueReference="208" description="Obstacle 4 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="obstacle4_half_extents[3]" valueReference="209" description="Obstacle 4 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="obstacle4_position0[1]" valueReference="210" description="Obstacle 4 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="obstacle4_position0[2]" valueReference="211" description="Obstacle 4 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="obstacle4_position0[3]" valueReference="212" description="Obstacle 4 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="-10"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="obstacle4_orientation0[1]" valueReference="213" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="obstacle4_orientation0[2]" valueReference="214" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="obstacle4_orientation0[3]" valueReference="215" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="obstacle4_velocity0[1]" valueReference="216" description="Obstacle 4 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="obstacle4_velocity0[2]" valueReference="217" description="Obstacle 4 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="obstacle4_velocity0[3]" valueReference="218" description="Obstacle 4 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="obstacle5_kind" valueReference="219" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="5"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="obstacle5_exempt_capsules" valueReference="220" description="Obstacle 5: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="511" start="3"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="obstacle5_radius" valueReference="221" description="Obstacle 5 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="obstacle5_half_length" valueReference="222" description="Obstacle 5 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="obstacle5_half_extents[1]" valueReference="223" description="Obstacle 5 box half edge lengths along its own axes, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="obstacle5_half_extents[2]" valueReference="224" description="Obstacle 5 box half edge lengths along its own axes, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="obstacle5_half_extents[3]" valueReference="225" description="Obstacle 5 box half edge lengths along its own axes, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.05"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="obstacle5_position0[1]" valueReference="226" description="Obstacle 5 centre at t = 0, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="obstacle5_position0[2]" valueReference="227" description="Obstacle 5 centre at t = 0, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="obstacle5_position0[3]" valueReference="228" description="Obstacle 5 centre at t = 0, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="obstacle5_orientation0[1]" valueReference="229" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="obstacle5_orientation0[2]" valueReference="230" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="obstacle5_orientation0[3]" valueReference="231" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis, element 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="obstacle5_velocity0[1]" valueReference="232" description="Obstacle 5 constant velocity, base frame, when not from inputs, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="obstacle5_velocity0[2]" valueReference="233" description="Obstacle 5 constant velocity, base frame, when not from inputs, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="obstacle5_velocity0[3]" valueReference="234" description="Obstacle 5 constant velocity, base frame, when not from inputs, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="60" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="61" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="62" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="63" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="64" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="65" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="66" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="67" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="69" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="70" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="71" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="72" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="75" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="76" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="77" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="78" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="79" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="80" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="81" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="82" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="83" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="84" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="85" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="88" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="89" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
