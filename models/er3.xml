<!--
  Efort ER3 6-DOF industrial arm (3 kg payload class), as used in the observer paper:
  Cong, Cheng, Hu, Control Theory & Applications 2022, section 4.1, Table 1 (DH parameters).

  KINEMATICS (the only numbers published)
  Table 1, rows i = 1..6, columns printed as a_{i-1}, alpha_{i-1}, d_i, theta_i:
      i   a [m]   alpha [rad]   d [m]    theta offset [rad]
      1   0       pi/2          0.3675   0
      2   0.295   0             0        pi/2
      3   0.037   pi/2          0        0
      4   0       pi/2          0.2955   0
      5   0       -pi/2         0        0
      6   0       0             0.0785   0
  Reading. Taken literally as modified (Craig) DH, T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1})
  RotZ(theta_i) TransZ(d_i), joint 1 would be horizontal in the base frame and joint 2 parallel
  to joint 1 (alpha_1 = 0): not an articulated 6R arm, and the 0.3675 m base height would be
  measured along a horizontal axis. Read as standard (distal) DH with each row's (a, alpha) as
  link i's own, T_{i-1,i} = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i), it is a
  PUMA-like arm: vertical joint 1, shoulder height 0.3675, upper arm 0.295, elbow offset 0.037,
  forearm 0.2955, spherical wrist (axes 4, 5, 6 meet), flange 0.0785 beyond the wrist centre;
  reach about 0.67 m. armbench uses the standard-DH reading. tests/test_er3_model.cc checks that
  this model's "flange" site equals the standard-DH FK of src/model/dh.h to 1e-9 at random q,
  and documents the rejected reading (its axes 1 and 2 are parallel and horizontal, and
  alpha_5 = a_5 = 0 makes axes 5 and 6 one line, leaving 5 usable DOF).
  Pose at q = 0 (standard reading): upper arm vertical, forearm horizontal along +x, flange
  pointing along +x.

  Body frames. World = DH base frame {0} (z up, on the mounting plane, floor at z = 0).
  Body i is frame {i-1} turned by joint i: B_i = T_{0,i-1} RotZ(offset_i) RotZ(q_i), so the hinge
  is the body z axis at the body origin, and body i sits in body i-1 at
      pos   = (a_{i-1}, 0, d_{i-1})      (previous row's a and d, standard DH)
      euler = (alpha_{i-1}, 0, offset_i) (intrinsic x-y-z: RotX(alpha_{i-1}) RotZ(offset_i))
  with row 0 = 0. The flange site is frame {6} = (a_6, 0, d_6) with RotX(alpha_6) in body 6.
  In body i, link i runs from the origin to (a_i, 0, d_i).

  INERTIA (not published; assumptions, chosen to be plausible for a 3 kg-payload cast-aluminium
  arm of this size). Link masses lump casting, motor, gearbox and cabling; they follow the
  shoulder-heavy distribution of a published small arm (UR3 link masses as given with Universal
  Robots' DH parameters: 2.0, 3.42, 1.26, 0.8, 0.8, 0.35 kg), scaled up about 2x for a geared
  cast industrial arm, so that the moving mass lands in the 20-30 kg range assumed for a 3 kg
  class arm of 0.67 m reach. Each link's inertia is that of a uniform solid cylinder of its
  envelope with the link's mass (radius r, length h; axial m r^2/2, transverse
  m (3 r^2 + h^2)/12), principal axes along the body axes; the COM lies on the link's DH segment.
      link  mass  COM in body frame     envelope (axis; r, h)       diag inertia [kg m^2]
      1     7.0   (0, 0, 0.27)          z; 0.08, 0.22 (turret)      0.039433 0.039433 0.0224
      2     6.0   (0.13, 0, 0)          x; 0.05, 0.35 (upper arm)   0.0075   0.065    0.065
      3     3.5   (0.03, 0, 0)          z; 0.06, 0.14 (elbow)       0.008867 0.008867 0.0063
      4     3.0   (0, 0, 0.13)          z; 0.04, 0.30 (forearm)     0.0237   0.0237   0.0024
      5     1.2   (0, 0.01, 0)          z; 0.035, 0.09 (wrist)      0.001178 0.001178 0.000735
      6     0.4   (0, 0, 0.05)          z; 0.03, 0.06 (flange)      0.00021  0.00021  0.00018
  Moving mass 21.1 kg (+ a fixed base, assumed ~5 kg, that is world geometry with no dynamics).
  No payload is included; add a body under link6 for payload studies.

  Armature = reflected motor inertia J_rotor * N^2 (assumed servo sizes and gear ratios):
      J1: 400 W rotor 2.6e-5 kg m^2, N = 120  ->  0.3744
      J2: 400 W rotor 2.6e-5 kg m^2, N = 120  ->  0.3744
      J3: 200 W rotor 1.4e-5 kg m^2, N = 100  ->  0.14
      J4: 100 W rotor 6.5e-6 kg m^2, N = 100  ->  0.065
      J5: 100 W rotor 6.5e-6 kg m^2, N = 100  ->  0.065
      J6: 100 W rotor 6.5e-6 kg m^2, N = 80   ->  0.0416
  No MJCF damping or frictionloss: joint friction is eq. (2) of the paper, applied by the
  engine from the scenario.

  Joint ranges (typical ER3-class values, assumed; no datasheet at hand), deg:
      J1 +-170, J2 +-135, J3 +-150, J4 +-170, J5 +-120, J6 +-360.
  Torque limits (ctrlrange) = rated continuous output torque of the assumed drives,
  rated motor torque (P / (3000 rpm): 400 W 1.27, 200 W 0.64, 100 W 0.32 N m) x N x 0.8
  assumed gear efficiency, rounded down:
      J1 1.27*120*0.8 = 122 -> 120;  J2 -> 120;  J3 0.64*100*0.8 = 51 -> 50;
      J4, J5 0.32*100*0.8 = 25.6 -> 25;  J6 0.32*80*0.8 = 20.5 -> 20   [N m]
  Check (tests/test_er3_model.cc): max static gravity torque with a 3 kg point payload at the
  flange, over all q (GravityBounds), is J1 0, J2 60.0, J3 20.2, J4 2.6, J5 2.6, J6 0 N m,
  so every limit is at least twice that, leaving the rest for acceleration and friction
  (without payload: J2 40.3, J3 9.2, J4 0.31, J5 0.31 N m).

  SIMULATION: 1 ms Euler (armbench rule); no contacts at all (every geom contype = conaffinity
  = 0 through the default class), so the arm may pass through itself and the floor, which is a
  visual marker only.
-->
<mujoco model="efort_er3">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.28 0.32" rgb2="0.18 0.2 0.23"
             width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="base" rgba="0.25 0.25 0.28 1"/>
    <material name="link" rgba="0.92 0.92 0.9 1"/>
    <material name="joint" rgba="0.85 0.45 0.1 1"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="link"/>
    <joint type="hinge" axis="0 0 1" limited="true" damping="0" frictionloss="0"/>
    <motor gear="1" ctrllimited="true"/>
  </default>

  <worldbody>
    <light name="key" pos="1.0 0.8 2.5" dir="-0.35 -0.3 -1" directional="true"
           diffuse="0.8 0.8 0.8"/>
    <light name="fill" pos="-1.0 -1.0 2.0" dir="0.4 0.4 -1" directional="true"
           diffuse="0.3 0.3 0.3"/>
    <!-- Looks at the arm's middle (0.15, 0, 0.45) from the front-right, 1.39 m away:
         x = forward x up, y = back x x for forward = (-1.1, -0.75, -0.4). -->
    <camera name="front" pos="1.25 0.75 0.85" xyaxes="-0.75 1.1 0 -0.44 -0.3 1.7725" fovy="45"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="floor"/>
    <!-- Fixed base casting (visual only; the world body has no dynamics). -->
    <geom name="base" type="cylinder" fromto="0 0 0 0 0 0.16" size="0.09" material="base"/>

    <body name="link1" pos="0 0 0">
      <joint name="j1" range="-2.96705972839036 2.96705972839036" armature="0.3744"/>
      <inertial pos="0 0 0.27" mass="7.0" diaginertia="0.039433 0.039433 0.0224"/>
      <geom type="cylinder" fromto="0 0 0.16 0 0 0.33" size="0.075"/>
      <geom type="cylinder" fromto="0 0.075 0.3675 0 -0.075 0.3675" size="0.065" material="joint"/>

      <!-- pos = (a_1, 0, d_1), euler = (alpha_1, 0, offset_2) -->
      <body name="link2" pos="0 0 0.3675" euler="1.5707963267948966 0 1.5707963267948966">
        <joint name="j2" range="-2.356194490192345 2.356194490192345" armature="0.3744"/>
        <inertial pos="0.13 0 0" mass="6.0" diaginertia="0.0075 0.065 0.065"/>
        <geom type="capsule" fromto="0 0 0 0.295 0 0" size="0.045"/>

        <!-- pos = (a_2, 0, d_2), euler = (alpha_2, 0, offset_3) -->
        <body name="link3" pos="0.295 0 0" euler="0 0 0">
          <joint name="j3" range="-2.6179938779914944 2.6179938779914944" armature="0.14"/>
          <inertial pos="0.03 0 0" mass="3.5" diaginertia="0.008867 0.008867 0.0063"/>
          <geom type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.055" material="joint"/>
          <geom type="capsule" fromto="0 0 0 0.037 0 0" size="0.045"/>
          <!-- J4 motor housing behind the forearm root (the forearm runs along -y here). -->
          <geom type="cylinder" fromto="0.037 0.07 0 0.037 -0.04 0" size="0.045"/>

          <!-- pos = (a_3, 0, d_3), euler = (alpha_3, 0, offset_4) -->
          <body name="link4" pos="0.037 0 0" euler="1.5707963267948966 0 0">
            <joint name="j4" range="-2.96705972839036 2.96705972839036" armature="0.065"/>
            <inertial pos="0 0 0.13" mass="3.0" diaginertia="0.0237 0.0237 0.0024"/>
            <geom type="capsule" fromto="0 0 0.04 0 0 0.255" size="0.038"/>

            <!-- pos = (a_4, 0, d_4), euler = (alpha_4, 0, offset_5) -->
            <body name="link5" pos="0 0 0.2955" euler="1.5707963267948966 0 0">
              <joint name="j5" range="-2.0943951023931953 2.0943951023931953" armature="0.065"/>
              <inertial pos="0 0.01 0" mass="1.2" diaginertia="0.001178 0.001178 0.000735"/>
              <geom type="cylinder" fromto="0 0 -0.04 0 0 0.04" size="0.035" material="joint"/>

              <!-- pos = (a_5, 0, d_5), euler = (alpha_5, 0, offset_6) -->
              <body name="link6" pos="0 0 0" euler="-1.5707963267948966 0 0">
                <joint name="j6" range="-6.283185307179586 6.283185307179586" armature="0.0416"/>
                <inertial pos="0 0 0.05" mass="0.4" diaginertia="0.00021 0.00021 0.00018"/>
                <geom type="cylinder" fromto="0 0 0.03 0 0 0.0785" size="0.03"/>
                <!-- Tool flange = DH frame {6}: (a_6, 0, d_6), RotX(alpha_6 = 0). -->
                <site name="flange" pos="0 0 0.0785" size="0.01" rgba="0.9 0.1 0.1 1"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- One plain motor per joint, joint order, torque at the joint (gear 1), limits above. -->
  <actuator>
    <motor name="m1" joint="j1" ctrlrange="-120 120"/>
    <motor name="m2" joint="j2" ctrlrange="-120 120"/>
    <motor name="m3" joint="j3" ctrlrange="-50 50"/>
    <motor name="m4" joint="j4" ctrlrange="-25 25"/>
    <motor name="m5" joint="j5" ctrlrange="-25 25"/>
    <motor name="m6" joint="j6" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
