<!--
  AMOS II v2 with backbone joint (useBack=1), for MuJoCo 4 (the official package, cmake/mujoco.cmake).
  Dimensions, masses, joint ranges and sensor placements follow the lpzrobots model
  (the numbers are given below where they are used); units are m, kg, degrees (compiler angle="degree").

  Frames. The trunk frame of lpzrobots (origin at the 0.43 m trunk centre, x forward, y left, z up)
  is split into two bodies:
    rear   root body with the freejoint; frame at the rear-box centre (trunk x = -0.06).
           Box 0.31 x 0.07 x 0.065, 2.1628 kg. Carries the middle and hind legs.
    front  child of rear through hinge BJ at trunk x = +0.095, z = 0 (the rear face of the front box);
           frame at the front-box centre (trunk x = +0.155). Box 0.12 x 0.07 x 0.065, 0.8372 kg.
           Carries the front legs and the two front range ("ultrasonic") sensors.
  Leg attachment (trunk frame): TC axes at x = +0.175 / +0.025 / -0.165 (front / middle / hind),
  y = +-0.080 (after the fixed 0.045 m shoulder), z = +0.0325 (the trunk's top face).

  Legs. Each leg is a chain coxa (TC, vertical hinge, 0.035 m) -> femur (CTr, horizontal hinge along
  the body axis, 0.060 m) -> tibia (FTi, parallel to CTr) -> foot. Segments are capsules centred
  between their joints, as in lpzrobots. The foot is RIGID: a welded body (no slider; lpzrobots'
  2 mm foot spring is preloaded to ~38 N and so only yields on impacts) holding a capsule of radius
  0.015 centred 0.100 m from the FTi axis, so the foot tip is 0.1215 m from FTi and the CTr -> tip
  distance of a straight leg is 0.1815 m. The shoulder capsule is a fixed geom on the trunk body with
  zero mass (lpzrobots silently drops the shoulder mass: its shoulder geom has no body of its own).
  Masses: coxa, femur, tibia 0.19205 kg each, foot 0.04043 kg; total 3.0 + 6 * 0.61658 = 6.6995 kg.
  Inertias follow from uniform-density geoms (inertiafromgeom).

  Joint signs (common/amos2.h; MuJoCo joint angle q in the table, + as stated, same on both sides:
  the left and right legs have mirrored axes so equal commands give mirror-symmetric motion):
    TC   q = 70 m deg (front, hind), 60 m deg (middle)   + = protraction (foot forward)
    CTr  q = 75 m deg                                    + = femur up
    FTi  q = (55 m - 75) deg, range [-130, -20]          q = 0 would be the tibia in line with the
                                                        femur; - = flexion (tibia down)
    BJ   q = 45 m deg                                    + = front segment pitches up
  so the normalized joint angle (SensorFrame::joint_angle) is a linear function of q.

  Actuators. One `motor` per joint (gear 1, ctrl = torque in N m), named like the AMOS II motors.
  Their torque is computed in C++ each physics step by the servo model of sim/servo.h
  (lpzrobots' velocity servo with tanh torque cap, in an equivalent spring + implicit-damping form):
  the actuator gives the spring torque P tanh(2e/range), and the servo sets each joint's damping
  (its velocity loop, integrated implicitly by MuJoCo's Euler integrator) every physics step and the
  FTi frictionloss at load time; damping and frictionloss in this file are therefore 0.

  Collisions. Every robot geom collides with the world (contype 2, conaffinity 1: world geoms keep
  MuJoCo's default contype = conaffinity = 1). Robot geoms never collide with each other (no leg-leg or
  leg-trunk contacts): lpzrobots allows some self-collisions, but with 0.15 / 0.19 m leg spacing they
  hardly occur in the walking range, and excluding them keeps random commands free of stuck legs.
  Contact softness and friction come from the world geoms (courses give the terrain priority).

  Sensors.
    <R0..L2>_touch    touch site around each foot capsule (N); Simulation maps it to foot_contact.
    FR_us, FL_us      rangefinders on the front face of the front box, (0.06, -+0.0175, -0.0075) in
                      the front-box frame, rays horizontal and diverging 14 deg outward (right sensor
                      to the right), range 0.40 m (cutoff).
    <R0..L2>_ir       rangefinders on the front face of each tibia, 0.064 m from FTi, pointing forward
                      (perpendicular to the tibia) and tilted along the tibia by 23.6 / 5 / -14.7 deg
                      (front / middle / hind; + = toward the foot). lpzrobots' range is 0.0129 m;
                      this model uses 0.05 m (cutoff; Simulation normalizes with the same value).
                      The ray directions follow lpzrobots' sensor mounts only approximately.
    rear_pos, rear_quat  framepos / framequat of the rear body.

  World insertion. This file holds the robot only (no floor, no terrain). Simulation (sim/simulation.cc)
  replaces the two marker comments COURSE_ASSET and COURSE_WORLDBODY below with the course's
  asset_xml and worldbody_xml before compiling, and sets opt.timestep = control_period / substeps.
-->
<mujoco model="amos2">
  <compiler angle="degree" inertiafromgeom="true" autolimits="true"/>
  <!-- timestep is overwritten by Simulation (control_period / substeps); Euler: implicit joint damping.
       jacobian="sparse": the constraint Jacobian in sparse form (MuJoCo picks dense below 60 dofs;
       this model has 25). The same trajectories (60 s of tetrapod on flat ground: distance equal
       to 1e-15) at 1.2-1.5x the steps per second (bench/realtime_bench). A Newton tolerance of 1e-5
       instead of 1e-8 was measured too and not taken: flat 60 s 0.1 % shorter, other courses
       different runs, for +0-20 % speed.
       island="disable": MuJoCo's constraint islands pay off for several bodies that touch apart;
       the one robot and the static world make one island, and finding it costs 2-3 % of a step
       (bench/sim_bench). Its trajectories are the same, bit for bit. -->
  <option timestep="0.00465" integrator="Euler" gravity="0 0 -9.81" cone="elliptic" jacobian="sparse">
    <flag island="disable"/>
  </option>
  <!-- memory for rough terrain: njmax (a legacy attribute in MuJoCo 4) reserves the arena memory
       that 1200 constraints would need; a full arena or contact buffer is a warning -> kUnstable -->
  <size nconmax="300" njmax="1200"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>

  <!-- all robot defaults live in class "amos2" (childclass of the rear body), so the course's
       geoms keep MuJoCo's defaults (contype = conaffinity = 1) -->
  <default>
    <default class="amos2">
      <joint type="hinge" limited="true" damping="0" frictionloss="0" armature="0"/>
      <geom contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
      <default class="trunk"><geom type="box" material="trunk"/></default>
      <default class="shoulder"><geom type="capsule" size="0.0129" mass="0" material="leg"/></default>
      <default class="coxa"><geom type="capsule" size="0.0172" mass="0.19205" material="leg"/></default>
      <default class="femur"><geom type="capsule" size="0.0129" mass="0.19205" material="leg"/></default>
      <default class="tibia"><geom type="capsule" size="0.013" mass="0.19205" material="tibia"/></default>
      <default class="foot"><geom type="capsule" size="0.015" mass="0.04043" material="foot"/></default>
      <default class="tc"><joint range="-70 70"/></default>
      <default class="ctr"><joint range="-75 75"/></default>
      <default class="fti"><joint range="-130 -20"/></default>
      <!-- touch volume: a capsule 5 mm thicker than the foot -->
      <default class="touch"><site type="capsule" size="0.02" rgba="0.2 0.8 0.2 0.15" group="3"/></default>
      <default class="ir"><site type="sphere" size="0.004" rgba="0.9 0.2 0.2 1" group="3"/></default>
      <default class="us"><site type="sphere" size="0.005" rgba="0.9 0.6 0.1 1" group="3"/></default>
    </default>
  </default>

  <asset>
    <material name="trunk" rgba="0.80 0.80 0.82 1" specular="0.4" shininess="0.3"/>
    <material name="leg" rgba="0.25 0.25 0.28 1"/>
    <material name="tibia" rgba="0.85 0.55 0.15 1"/>
    <material name="foot" rgba="0.10 0.10 0.10 1"/>
    <!-- COURSE_ASSET -->
  </asset>

  <worldbody>
    <!-- COURSE_WORLDBODY -->
    <!-- the robot; Simulation sets the freejoint pose at Reset() (start pose, standing posture) -->
    <body name="rear" pos="0 0 0.1" childclass="amos2">
      <freejoint name="root"/>
      <light name="track" mode="trackcom" pos="0.6 -0.6 2.0" dir="-0.25 0.25 -1" diffuse="0.6 0.6 0.6"
             castshadow="true"/>
      <geom name="rear" class="trunk" size="0.155 0.035 0.0325" mass="2.1628"/>
      <!-- leg R1: shoulder (fixed), TC, CTr, FTi, rigid foot -->
      <geom name="R1_shoulder" class="shoulder" fromto="0.085 -0.035 0.0325  0.085 -0.08 0.0325"/>
      <body name="R1_coxa" pos="0.085 -0.08 0.0325">
        <joint name="TR1" class="tc" axis="0 0 1" range="-60 60"/>
        <geom name="R1_coxa" class="coxa" fromto="0 0 0  0 -0.035 0"/>
        <body name="R1_femur" pos="0 -0.035 0">
          <joint name="CR1" class="ctr" axis="-1 0 0"/>
          <geom name="R1_femur" class="femur" fromto="0 0 0  0 -0.06 0"/>
          <body name="R1_tibia" pos="0 -0.06 0">
            <joint name="FR1" class="fti" axis="-1 0 0"/>
            <geom name="R1_tibia" class="tibia" fromto="0 0 0  0 -0.087 0"/>
            <site name="R1_ir" class="ir" pos="0.013 -0.064 0" zaxis="0.9962 -0.0872 0"/>
            <body name="R1_foot" pos="0 -0.1 0">
              <geom name="R1_foot" class="foot" fromto="0 0.0065 0  0 -0.0065 0"/>
              <site name="R1_touch" class="touch" fromto="0 0.0065 0  0 -0.0065 0"/>
            </body>
          </body>
        </body>
      </body>
      <!-- leg L1: shoulder (fixed), TC, CTr, FTi, rigid foot -->
      <geom name="L1_shoulder" class="shoulder" fromto="0.085 0.035 0.0325  0.085 0.08 0.0325"/>
      <body name="L1_coxa" pos="0.085 0.08 0.0325">
        <joint name="TL1" class="tc" axis="0 0 -1" range="-60 60"/>
        <geom name="L1_coxa" class="coxa" fromto="0 0 0  0 0.035 0"/>
        <body name="L1_femur" pos="0 0.035 0">
          <joint name="CL1" class="ctr" axis="1 0 0"/>
          <geom name="L1_femur" class="femur" fromto="0 0 0  0 0.06 0"/>
          <body name="L1_tibia" pos="0 0.06 0">
            <joint name="FL1" class="fti" axis="1 0 0"/>
            <geom name="L1_tibia" class="tibia" fromto="0 0 0  0 0.087 0"/>
            <site name="L1_ir" class="ir" pos="0.013 0.064 0" zaxis="0.9962 0.0872 0"/>
            <body name="L1_foot" pos="0 0.1 0">
              <geom name="L1_foot" class="foot" fromto="0 -0.0065 0  0 0.0065 0"/>
              <site name="L1_touch" class="touch" fromto="0 -0.0065 0  0 0.0065 0"/>
            </body>
          </body>
        </body>
      </body>
      <!-- leg R2: shoulder (fixed), TC, CTr, FTi, rigid foot -->
      <geom name="R2_shoulder" class="shoulder" fromto="-0.105 -0.035 0.0325  -0.105 -0.08 0.0325"/>
      <body name="R2_coxa" pos="-0.105 -0.08 0.0325">
        <joint name="TR2" class="tc" axis="0 0 1" range="-70 70"/>
        <geom name="R2_coxa" class="coxa" fromto="0 0 0  0 -0.035 0"/>
        <body name="R2_femur" pos="0 -0.035 0">
          <joint name="CR2" class="ctr" axis="-1 0 0"/>
          <geom name="R2_femur" class="femur" fromto="0 0 0  0 -0.06 0"/>
          <body name="R2_tibia" pos="0 -0.06 0">
            <joint name="FR2" class="fti" axis="-1 0 0"/>
            <geom name="R2_tibia" class="tibia" fromto="0 0 0  0 -0.087 0"/>
            <site name="R2_ir" class="ir" pos="0.013 -0.064 0" zaxis="0.9673 0.2538 0"/>
            <body name="R2_foot" pos="0 -0.1 0">
              <geom name="R2_foot" class="foot" fromto="0 0.0065 0  0 -0.0065 0"/>
              <site name="R2_touch" class="touch" fromto="0 0.0065 0  0 -0.0065 0"/>
            </body>
          </body>
        </body>
      </body>
      <!-- leg L2: shoulder (fixed), TC, CTr, FTi, rigid foot -->
      <geom name="L2_shoulder" class="shoulder" fromto="-0.105 0.035 0.0325  -0.105 0.08 0.0325"/>
      <body name="L2_coxa" pos="-0.105 0.08 0.0325">
        <joint name="TL2" class="tc" axis="0 0 -1" range="-70 70"/>
        <geom name="L2_coxa" class="coxa" fromto="0 0 0  0 0.035 0"/>
        <body name="L2_femur" pos="0 0.035 0">
          <joint name="CL2" class="ctr" axis="1 0 0"/>
          <geom name="L2_femur" class="femur" fromto="0 0 0  0 0.06 0"/>
          <body name="L2_tibia" pos="0 0.06 0">
            <joint name="FL2" class="fti" axis="1 0 0"/>
            <geom name="L2_tibia" class="tibia" fromto="0 0 0  0 0.087 0"/>
            <site name="L2_ir" class="ir" pos="0.013 0.064 0" zaxis="0.9673 -0.2538 0"/>
            <body name="L2_foot" pos="0 0.1 0">
              <geom name="L2_foot" class="foot" fromto="0 -0.0065 0  0 0.0065 0"/>
              <site name="L2_touch" class="touch" fromto="0 -0.0065 0  0 0.0065 0"/>
            </body>
          </body>
        </body>
      </body>
      <!-- front segment on the backbone joint -->
      <body name="front" pos="0.215 0 0">
        <joint name="BJ" pos="-0.06 0 0" axis="0 -1 0" range="-45 45"/>
        <geom name="front" class="trunk" size="0.06 0.035 0.0325" mass="0.8372"/>
        <site name="FR_us" class="us" pos="0.06 -0.0175 -0.0075" zaxis="0.970 -0.243 0"/>
        <site name="FL_us" class="us" pos="0.06 0.0175 -0.0075" zaxis="0.970 0.243 0"/>
          <!-- leg R0: shoulder (fixed), TC, CTr, FTi, rigid foot -->
          <geom name="R0_shoulder" class="shoulder" fromto="0.02 -0.035 0.0325  0.02 -0.08 0.0325"/>
          <body name="R0_coxa" pos="0.02 -0.08 0.0325">
            <joint name="TR0" class="tc" axis="0 0 1" range="-70 70"/>
            <geom name="R0_coxa" class="coxa" fromto="0 0 0  0 -0.035 0"/>
            <body name="R0_femur" pos="0 -0.035 0">
              <joint name="CR0" class="ctr" axis="-1 0 0"/>
              <geom name="R0_femur" class="femur" fromto="0 0 0  0 -0.06 0"/>
              <body name="R0_tibia" pos="0 -0.06 0">
                <joint name="FR0" class="fti" axis="-1 0 0"/>
                <geom name="R0_tibia" class="tibia" fromto="0 0 0  0 -0.087 0"/>
                <site name="R0_ir" class="ir" pos="0.013 -0.064 0" zaxis="0.9164 -0.4003 0"/>
                <body name="R0_foot" pos="0 -0.1 0">
                  <geom name="R0_foot" class="foot" fromto="0 0.0065 0  0 -0.0065 0"/>
                  <site name="R0_touch" class="touch" fromto="0 0.0065 0  0 -0.0065 0"/>
                </body>
              </body>
            </body>
          </body>
          <!-- leg L0: shoulder (fixed), TC, CTr, FTi, rigid foot -->
          <geom name="L0_shoulder" class="shoulder" fromto="0.02 0.035 0.0325  0.02 0.08 0.0325"/>
          <body name="L0_coxa" pos="0.02 0.08 0.0325">
            <joint name="TL0" class="tc" axis="0 0 -1" range="-70 70"/>
            <geom name="L0_coxa" class="coxa" fromto="0 0 0  0 0.035 0"/>
            <body name="L0_femur" pos="0 0.035 0">
              <joint name="CL0" class="ctr" axis="1 0 0"/>
              <geom name="L0_femur" class="femur" fromto="0 0 0  0 0.06 0"/>
              <body name="L0_tibia" pos="0 0.06 0">
                <joint name="FL0" class="fti" axis="1 0 0"/>
                <geom name="L0_tibia" class="tibia" fromto="0 0 0  0 0.087 0"/>
                <site name="L0_ir" class="ir" pos="0.013 0.064 0" zaxis="0.9164 0.4003 0"/>
                <body name="L0_foot" pos="0 0.1 0">
                  <geom name="L0_foot" class="foot" fromto="0 -0.0065 0  0 0.0065 0"/>
                  <site name="L0_touch" class="touch" fromto="0 -0.0065 0  0 0.0065 0"/>
                </body>
              </body>
            </body>
          </body>
      </body>
    </body>
  </worldbody>

  <!-- servo torques (N m), computed in C++ (sim/servo.h); ctrlrange = +-P (26.75 legs, 80.26 BJ) -->
  <actuator>
    <motor name="TR0" joint="TR0" ctrlrange="-26.75 26.75"/>
    <motor name="TR1" joint="TR1" ctrlrange="-26.75 26.75"/>
    <motor name="TR2" joint="TR2" ctrlrange="-26.75 26.75"/>
    <motor name="TL0" joint="TL0" ctrlrange="-26.75 26.75"/>
    <motor name="TL1" joint="TL1" ctrlrange="-26.75 26.75"/>
    <motor name="TL2" joint="TL2" ctrlrange="-26.75 26.75"/>
    <motor name="CR0" joint="CR0" ctrlrange="-26.75 26.75"/>
    <motor name="CR1" joint="CR1" ctrlrange="-26.75 26.75"/>
    <motor name="CR2" joint="CR2" ctrlrange="-26.75 26.75"/>
    <motor name="CL0" joint="CL0" ctrlrange="-26.75 26.75"/>
    <motor name="CL1" joint="CL1" ctrlrange="-26.75 26.75"/>
    <motor name="CL2" joint="CL2" ctrlrange="-26.75 26.75"/>
    <motor name="FR0" joint="FR0" ctrlrange="-26.75 26.75"/>
    <motor name="FR1" joint="FR1" ctrlrange="-26.75 26.75"/>
    <motor name="FR2" joint="FR2" ctrlrange="-26.75 26.75"/>
    <motor name="FL0" joint="FL0" ctrlrange="-26.75 26.75"/>
    <motor name="FL1" joint="FL1" ctrlrange="-26.75 26.75"/>
    <motor name="FL2" joint="FL2" ctrlrange="-26.75 26.75"/>
    <motor name="BJ" joint="BJ" ctrlrange="-80.26 80.26"/>
  </actuator>

  <sensor>
    <touch name="R0_touch" site="R0_touch"/>
    <touch name="R1_touch" site="R1_touch"/>
    <touch name="R2_touch" site="R2_touch"/>
    <touch name="L0_touch" site="L0_touch"/>
    <touch name="L1_touch" site="L1_touch"/>
    <touch name="L2_touch" site="L2_touch"/>
    <rangefinder name="FR_us" site="FR_us" cutoff="0.40"/>
    <rangefinder name="FL_us" site="FL_us" cutoff="0.40"/>
    <rangefinder name="R0_ir" site="R0_ir" cutoff="0.05"/>
    <rangefinder name="R1_ir" site="R1_ir" cutoff="0.05"/>
    <rangefinder name="R2_ir" site="R2_ir" cutoff="0.05"/>
    <rangefinder name="L0_ir" site="L0_ir" cutoff="0.05"/>
    <rangefinder name="L1_ir" site="L1_ir" cutoff="0.05"/>
    <rangefinder name="L2_ir" site="L2_ir" cutoff="0.05"/>
    <framepos name="rear_pos" objtype="body" objname="rear"/>
    <framequat name="rear_quat" objtype="body" objname="rear"/>
  </sensor>
</mujoco>
