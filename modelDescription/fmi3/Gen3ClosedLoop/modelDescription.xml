<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Gen3ClosedLoop" instantiationToken="{7d04b16a-1b3d-5231-9e28-453ac28b2e94}" description="Kinova Gen3 under E-APF planning and computed-torque control in one block: controller (Gen3Controller) and plant (Gen3Plant) at a fixed control period" generationTool="eapf-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Gen3ClosedLoop" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="obstacle1_position" valueReference="1" description="Obstacle 1 centre, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m" min="-100" max="100" start="0 0.7 0.9">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle1_velocity" valueReference="4" description="Obstacle 1 velocity, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle2_position" valueReference="7" description="Obstacle 2 centre, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m" min="-100" max="100" start="0 0.3 1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle2_velocity" valueReference="10" description="Obstacle 2 velocity, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle3_position" valueReference="13" description="Obstacle 3 centre, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m" min="-100" max="100" start="-0.3 0.1 1.1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle3_velocity" valueReference="16" description="Obstacle 3 velocity, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle4_position" valueReference="19" description="Obstacle 4 centre, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m" min="-100" max="100" start="0 0 -10">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle4_velocity" valueReference="22" description="Obstacle 4 velocity, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle5_position" valueReference="25" description="Obstacle 5 centre, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m" min="-100" max="100" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle5_velocity" valueReference="28" description="Obstacle 5 velocity, base frame; used when obstacles_from_inputs" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tau" valueReference="31" description="Commanded joint torques (computed torque)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q_d" valueReference="38" description="Reference joint angles" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qd_d" valueReference="45" description="Reference joint angular velocities" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qdd_d" valueReference="52" description="Reference joint angular accelerations" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="ee_position" valueReference="59" description="Measured end-effector position, base frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee_velocity" valueReference="62" description="Measured end-effector linear velocity, base frame" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="goal_distance" valueReference="65" description="End-effector distance to the goal pose&apos;s end effector" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="goal_speed" valueReference="66" description="End-effector speed relative to the (static) goal" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="obstacle_distance" valueReference="67" description="End-effector distance to the closest obstacle&apos;s surface (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="obstacle_speed" valueReference="68" description="End-effector speed relative to the closest obstacle" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="min_clearance" valueReference="69" description="Minimum whole-arm clearance (Gen3 capsules) to the obstacles (1e9 without obstacles)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="goal_error" valueReference="70" description="max_i |q_i - q_goal_i|" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="T_f" valueReference="71" description="Trajectory duration (plan-then-track; 0 if planning failed) or time the reactive planner reached the goal (0 until then)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Int32 name="closest_obstacle" valueReference="72" description="Slot (1-4) of the obstacle closest to the end effector, 0 = none" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="status" valueReference="73" description="0 planning, 1 tracking, 2 reached, 3 stalled (holding), 4 error (holding)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="saturated" valueReference="74" description="Bit i-1 set when joint i&apos;s torque was clamped at its effort limit" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="q_goal[1]" valueReference="75" description="Goal joint angles, joint 1" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5"/>
    <Float64 name="q_goal[2]" valueReference="76" description="Goal joint angles, joint 2" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.24" max="2.24" start="-0.8"/>
    <Float64 name="q_goal[3]" valueReference="77" description="Goal joint angles, joint 3" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.5"/>
    <Float64 name="q_goal[4]" valueReference="78" description="Goal joint angles, joint 4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.57" max="2.57" start="-0.9"/>
    <Float64 name="q_goal[5]" valueReference="79" description="Goal joint angles, joint 5" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.6"/>
    <Float64 name="q_goal[6]" valueReference="80" description="Goal joint angles, joint 6" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.09" max="2.09" start="0.3"/>
    <Float64 name="q_goal[7]" valueReference="81" description="Goal joint angles, joint 7" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-0.4"/>
    <Int32 name="mode" valueReference="82" description="0 plan-then-track (plan + optimise at initialisation, then track), 1 reactive (one planner step per planner_dt)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="gamma" valueReference="83" description="E-APF velocity scaling factor (paper Table I: 0.8); 0 = classic APF" causality="parameter" variability="fixed" initial="exact" min="0" max="0.999" start="0.8"/>
    <Float64 name="k_a" valueReference="84" description="Attractive gain (paper Table I: 5; at most 10 so that gamma*k_a &lt; 10, as the paper&apos;s velocity sign requires)" causality="parameter" variability="fixed" initial="exact" min="0" max="10" start="5"/>
    <Float64 name="k_r" valueReference="85" description="Repulsive gain, N.m^2 (paper Table I: 10; project default 0.02, see eapf_core::field::PROJECT_K_R)" causality="parameter" variability="fixed" initial="exact" min="0" max="10000" start="0.02"/>
    <Float64 name="rho_o" valueReference="86" description="Obstacle influence distance (paper Table I: 0.4 m; at least 0.01 m, above the 5 mm distance floor of the repulsive force)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10" start="0.4"/>
    <Boolean name="goal_factor" valueReference="87" description="Ge &amp; Cui goal-distance factor on the repulsive potential" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="escape" valueReference="88" description="Random-walk local-minimum escape" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="scheme" valueReference="89" description="Planner integration scheme: 0 second-order virtual mass (default), 1 first-order (the field commands the joint velocity or step; first_order_* apply)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="velocity_sign" valueReference="90" description="Sign of the E-APF velocity terms: 0 the scheme&apos;s preset, 1 the paper&apos;s printed sign (m_v = 1 + gamma k_a), 2 the consistent sign (m_v = 1)" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Int32 name="first_order_command" valueReference="91" description="First order: 0 joint velocity = force / m_v, 1 normalised joint step of first_order_step rad per tick" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="first_order_step" valueReference="92" description="First order, normalised step: joint step length per planner tick" causality="parameter" variability="fixed" initial="exact" unit="rad" min="1e-6" max="1" start="0.01"/>
    <Float64 name="first_order_braking" valueReference="93" description="First order, normalised step: braking distance (rad, or m with end-effector attraction); the step shrinks within it" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="10" start="0.05"/>
    <Int32 name="first_order_attraction" valueReference="94" description="First order: 0 joint attraction, 1 end effector attracted to the goal&apos;s end-effector position" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Boolean name="first_order_attractive_term" valueReference="95" description="First order: the attractive velocity term gamma k_a dv_e on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="first_order_repulsive_term" valueReference="96" description="First order: the repulsive velocity term on" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="first_order_difference" valueReference="97" description="First order: dv differenced 0 per tick, 1 per second" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="kp" valueReference="98" description="Computed-torque proportional gain (paper: 49 E-APF, 25 APF)" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0" max="10000" start="49"/>
    <Float64 name="kd" valueReference="99" description="Computed-torque derivative gain (paper: 11.2 E-APF, 10 APF)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="11.2"/>
    <Boolean name="saturate" valueReference="100" description="Clamp torques at the Gen3 effort limits (39 N.m joints 1-4, 9 N.m joints 5-7)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="velocity_limit" valueReference="101" description="Trajectory velocity limit (paper: 10 rad/s)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.001" max="100" start="10 10 10 10 10 10 10">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="acceleration_limit" valueReference="108" description="Trajectory acceleration limit (paper: 50 rad/s^2)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" min="0.001" max="10000" start="50 50 50 50 50 50 50">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="lambda" valueReference="115" description="Time weight of the optimiser: cost = jerk integral + lambda T_f" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000000000" start="100"/>
    <Float64 name="goal_tolerance" valueReference="116" description="status = reached when max_i |q_i - q_goal_i| is below this after T_f" causality="parameter" variability="fixed" initial="exact" unit="rad" min="1e-6" max="1" start="0.01"/>
    <Boolean name="obstacles_from_inputs" valueReference="117" description="Obstacle positions and velocities from the obstacle inputs; otherwise position0 + velocity0 t" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="planner_dt" valueReference="118" description="Reactive mode: planner step; a communication step h takes ceil(h/planner_dt) planner steps" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-5" max="0.1" start="0.001"/>
    <Float64 name="resync_threshold" valueReference="119" description="Reactive mode: the planner restarts from the measured state when they differ by more than this" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0" max="10" start="0.05"/>
    <Float64 name="model_payload_mass" valueReference="120" description="Payload mass the controller&apos;s model assumes (computed torque compensates it)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="20" start="0"/>
    <Float64 name="model_payload_com" valueReference="121" description="Centre of mass of the controller model&apos;s payload in the end-effector frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1" max="1" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="model_payload_inertia[1]" valueReference="124" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="model_payload_inertia[2]" valueReference="125" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="model_payload_inertia[3]" valueReference="126" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="model_payload_inertia[4]" valueReference="127" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="model_payload_inertia[5]" valueReference="128" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="model_payload_inertia[6]" valueReference="129" description="Inertia of the controller model&apos;s payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Boolean name="integral_action" valueReference="130" description="Computed torque with integral action and anti-windup (off: the paper&apos;s PD law)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="ki" valueReference="131" description="Integral gain (stable with an exact model when ki &lt; kd kp; start kp kd / 20)" causality="parameter" variability="fixed" initial="exact" unit="1/s3" min="0" max="100000" start="27.439999999999998"/>
    <Float64 name="integral_limit" valueReference="132" description="Anti-windup bound on the integral of the joint error per joint" causality="parameter" variability="fixed" initial="exact" unit="rad.s" min="1e-9" max="1000" start="2"/>
    <Int32 name="obstacle1_kind" valueReference="133" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="2"/>
    <Int32 name="obstacle1_exempt_capsules" valueReference="134" description="Obstacle 1: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact" min="0" max="511" start="0"/>
    <Float64 name="obstacle1_radius" valueReference="135" description="Obstacle 1 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.075"/>
    <Float64 name="obstacle1_half_length" valueReference="136" description="Obstacle 1 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.075"/>
    <Float64 name="obstacle1_half_extents" valueReference="137" description="Obstacle 1 box half edge lengths along its own axes" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05 0.05 0.05">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle1_position0" valueReference="140" description="Obstacle 1 centre at t = 0, base frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100" max="100" start="0 0.7 0.9">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle1_orientation0" valueReference="143" description="Obstacle 1 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle1_velocity0" valueReference="146" description="Obstacle 1 constant velocity, base frame, when not from inputs" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="obstacle2_kind" valueReference="149" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="1"/>
    <Int32 name="obstacle2_exempt_capsules" valueReference="150" description="Obstacle 2: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact" min="0" max="511" start="0"/>
    <Float64 name="obstacle2_radius" valueReference="151" description="Obstacle 2 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.1"/>
    <Float64 name="obstacle2_half_length" valueReference="152" description="Obstacle 2 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle2_half_extents" valueReference="153" description="Obstacle 2 box half edge lengths along its own axes" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05 0.05 0.05">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle2_position0" valueReference="156" description="Obstacle 2 centre at t = 0, base frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100" max="100" start="0 0.3 1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle2_orientation0" valueReference="159" description="Obstacle 2 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle2_velocity0" valueReference="162" description="Obstacle 2 constant velocity, base frame, when not from inputs" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="obstacle3_kind" valueReference="165" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="1"/>
    <Int32 name="obstacle3_exempt_capsules" valueReference="166" description="Obstacle 3: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact" min="0" max="511" start="0"/>
    <Float64 name="obstacle3_radius" valueReference="167" description="Obstacle 3 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.1"/>
    <Float64 name="obstacle3_half_length" valueReference="168" description="Obstacle 3 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle3_half_extents" valueReference="169" description="Obstacle 3 box half edge lengths along its own axes" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05 0.05 0.05">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle3_position0" valueReference="172" description="Obstacle 3 centre at t = 0, base frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100" max="100" start="-0.3 0.1 1.1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle3_orientation0" valueReference="175" description="Obstacle 3 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle3_velocity0" valueReference="178" description="Obstacle 3 constant velocity, base frame, when not from inputs" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="obstacle4_kind" valueReference="181" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="0"/>
    <Int32 name="obstacle4_exempt_capsules" valueReference="182" description="Obstacle 4: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact" min="0" max="511" start="0"/>
    <Float64 name="obstacle4_radius" valueReference="183" description="Obstacle 4 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle4_half_length" valueReference="184" description="Obstacle 4 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle4_half_extents" valueReference="185" description="Obstacle 4 box half edge lengths along its own axes" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05 0.05 0.05">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle4_position0" valueReference="188" description="Obstacle 4 centre at t = 0, base frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100" max="100" start="0 0 -10">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle4_orientation0" valueReference="191" description="Obstacle 4 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle4_velocity0" valueReference="194" description="Obstacle 4 constant velocity, base frame, when not from inputs" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="obstacle5_kind" valueReference="197" description="0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape&apos;s z axis)" causality="parameter" variability="fixed" initial="exact" min="0" max="5" start="5"/>
    <Int32 name="obstacle5_exempt_capsules" valueReference="198" description="Obstacle 5: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)" causality="parameter" variability="fixed" initial="exact" min="0" max="511" start="3"/>
    <Float64 name="obstacle5_radius" valueReference="199" description="Obstacle 5 radius (sphere, cylinder, capsule)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle5_half_length" valueReference="200" description="Obstacle 5 half length along its axis: half the cylinder height, half the capsule segment" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05"/>
    <Float64 name="obstacle5_half_extents" valueReference="201" description="Obstacle 5 box half edge lengths along its own axes" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.05 0.05 0.05">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle5_position0" valueReference="204" description="Obstacle 5 centre at t = 0, base frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100" max="100" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle5_orientation0" valueReference="207" description="Obstacle 5 roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape&apos;s z axis is a cylinder&apos;s or capsule&apos;s axis" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="obstacle5_velocity0" valueReference="210" description="Obstacle 5 constant velocity, base frame, when not from inputs" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-10" max="10" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q" valueReference="213" description="Joint angles" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qd" valueReference="220" description="Joint angular velocities" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q0[1]" valueReference="227" description="Initial joint angles, joint 1" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[2]" valueReference="228" description="Initial joint angles, joint 2" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.24" max="2.24" start="0"/>
    <Float64 name="q0[3]" valueReference="229" description="Initial joint angles, joint 3" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[4]" valueReference="230" description="Initial joint angles, joint 4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.57" max="2.57" start="0"/>
    <Float64 name="q0[5]" valueReference="231" description="Initial joint angles, joint 5" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="q0[6]" valueReference="232" description="Initial joint angles, joint 6" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-2.09" max="2.09" start="0"/>
    <Float64 name="q0[7]" valueReference="233" description="Initial joint angles, joint 7" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="qd0" valueReference="234" description="Initial joint angular velocities" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-10" max="10" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="payload_mass" valueReference="241" description="Point-mass payload at the end effector (model mismatch)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="20" start="0"/>
    <Float64 name="payload_com" valueReference="242" description="Payload centre of mass in the end-effector frame" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1" max="1" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="viscous_friction" valueReference="245" description="Viscous friction (torque -b*qd)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" max="100" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="coulomb_friction" valueReference="252" description="Coulomb friction (torque -fc*tanh(qd/coulomb_velocity))" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" max="50" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="coulomb_velocity" valueReference="259" description="Velocity scale smoothing the Coulomb friction" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-6" max="10" start="0.01"/>
    <Float64 name="max_step" valueReference="260" description="Largest internal step; a communication step h starts with ceil(h/max_step) equal substeps, at most 1e6 (a longer doStep is refused)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Int32 name="integrator" valueReference="261" description="0: error-controlled substeps (RK4 with an error estimate; Rosenbrock ROS34PW2, linearly implicit, when friction is stiff); 1: fixed-step RK4, ceil(h/max_step) equal substeps, refuses stiff friction" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="tolerance" valueReference="262" description="Local error tolerance per substep (integrator 0), relative and absolute" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.01" start="1e-6"/>
    <Float64 name="payload_inertia[1]" valueReference="263" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[2]" valueReference="264" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[3]" valueReference="265" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10" start="0"/>
    <Float64 name="payload_inertia[4]" valueReference="266" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 4" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="payload_inertia[5]" valueReference="267" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 5" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="payload_inertia[6]" valueReference="268" description="Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz, element 6" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10" max="10" start="0"/>
    <Float64 name="control_period" valueReference="269" description="Control tick; a communication step h takes ceil(h/control_period) ticks of h/n" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-5" max="0.1" start="0.001"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="31" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="38" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="45" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="52" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="68" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="69" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="72" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="73" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="74" dependencies="1 4 7 10 13 16 19 22 25 28"/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="220"/>
  </ModelStructure>
</fmiModelDescription>
