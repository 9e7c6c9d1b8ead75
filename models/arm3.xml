<!--
  3-DOF arm of the controller paper: Wang, Ji, Zhai, Control Theory & Applications 2023,
  40(6), section 4 (simulations 1-4). The paper's arm is that of its ref. [18] (Wang, Su,
  Zhang, ASME JDSMC 2017), whose parameters are not available here, so this model is designed
  to match everything section 4 states:
    - model eq. (5): H(q) qdd + C(q, qd) qd + D qd + g(q) = tau, n = 3;
    - D = diag(0.193, 0.852, 1.524) N m s/rad, linear damping -> MJCF joint damping below;
    - tau_max = [50 30 30] N m -> ctrlrange;
    - kappa_g = sup_q |g_i(q)| = [0, 3.085, 0.990] N m (Property 3, eq. (8));
    - q_d = [pi pi pi] rad from q(0) = 0 -> no joint limits, no contacts.
  Which geometry gives kappa_g1 = 0 and nonzero kappa_g2, kappa_g3: joint 1 turns about the
  vertical (gravity has no moment about it), joints 2 and 3 are parallel horizontal (pitch) axes.

  GEOMETRY (designed): a column (link 1) of height h1 = 0.25 m turning about world z; at its top
  the shoulder j2 and, l2 = 0.20 m further along link 2, the elbow j3; link 3 is l3 = 0.30 m
  long. At q = 0 links 2 and 3 point horizontally along +x; j2 and j3 turn about -y, so q2 > 0
  and q3 > 0 raise the arm. The COMs lie on the link axes, at lc2 = l2 / 2 = 0.10 m and
  lc3 = l3 / 2 = 0.15 m from the joints, so (g = 9.81 m/s^2)
      g1(q) = 0
      g2(q) = (m2 lc2 + m3 l2) g cos(q2) + m3 lc3 g cos(q2 + q3)
      g3(q) = m3 lc3 g cos(q2 + q3)
  and the bounds are attained at q2 = q3 = 0:
      kappa_g3 = m3 lc3 g                     = 0.990 N m
      kappa_g2 = (m2 lc2 + m3 (l2 + lc3)) g   = 3.085 N m.
  Solving with the chosen lengths:
      m3 = 0.990 / (9.81 * 0.15)                            = 0.67278287 kg
      m2 = ((3.085 - 0.990) / 9.81 - m3 * 0.20) / 0.10      = 0.79001019 kg
  (tests/test_arm3_model.cc recomputes the bounds with GravityBounds: [0, 3.085, 0.990] to
  well within 1e-3). m1 = 1.5 kg (column + shoulder motor) sits on the j1 axis, so it adds
  joint 1 inertia but no gravity.

  INERTIA: uniform solid cylinders of the given mass (radius r, length h; axial m r^2 / 2,
  transverse m (3 r^2 + h^2) / 12), principal axes along the link:
      link  mass [kg]    COM in body   r, h [m]     diag inertia [kg m^2]
      1     1.5          (0, 0, 0.125) 0.05, 0.25   0.00875    0.00875    0.001875  (axis z)
      2     0.79001019   (0.10, 0, 0)  0.02, 0.20   0.00015800 0.00271237 0.00271237 (axis x)
      3     0.67278287   (0.15, 0, 0)  0.02, 0.30   0.00013456 0.00511315 0.00511315 (axis x)
  Armature 0: the paper's eq. (5) has no separate rotor term (H(q) is the whole inertia), and
  nothing about the drives is stated.

  SIMULATION: 1 ms Euler (the paper's sampling period T = 1 ms); no contacts at all (every geom
  contype = conaffinity = 0 via the default class); the floor plane is a visual marker only.
-->
<mujoco model="arm3_wang2023">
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
    <material name="link" rgba="0.3 0.5 0.85 1"/>
    <material name="joint" rgba="0.85 0.45 0.1 1"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="link"/>
    <joint type="hinge" limited="false" armature="0" frictionloss="0"/>
    <motor gear="1" ctrllimited="true"/>
  </default>

  <worldbody>
    <light name="key" pos="1.0 0.8 2.5" dir="-0.35 -0.3 -1" directional="true"
           diffuse="0.8 0.8 0.8"/>
    <light name="fill" pos="-1.0 -1.0 2.0" dir="0.4 0.4 -1" directional="true"
           diffuse="0.3 0.3 0.3"/>
    <!-- Looks at (0.05, 0, 0.2) from the front-right, 1.12 m away:
         x = forward x up, y = back x x for forward = (-0.85, -0.6, -0.4). -->
    <camera name="front" pos="0.9 0.6 0.6" xyaxes="-0.6 0.85 0 -0.34 -0.24 1.0825" fovy="45"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="floor"/>
    <geom name="base" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.08" material="base"/>

    <body name="link1" pos="0 0 0">
      <!-- D_11 = 0.193 -->
      <joint name="j1" axis="0 0 1" damping="0.193"/>
      <inertial pos="0 0 0.125" mass="1.5" diaginertia="0.00875 0.00875 0.001875"/>
      <geom type="cylinder" fromto="0 0 0.03 0 0 0.25" size="0.04"/>
      <geom type="cylinder" fromto="0 0.04 0.25 0 -0.04 0.25" size="0.035" material="joint"/>

      <!-- shoulder at the column top, h1 = 0.25 -->
      <body name="link2" pos="0 0 0.25">
        <!-- D_22 = 0.852 -->
        <joint name="j2" axis="0 -1 0" damping="0.852"/>
        <inertial pos="0.1 0 0" mass="0.79001019" diaginertia="0.000158 0.00271237 0.00271237"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.02"/>

        <!-- elbow at l2 = 0.20 -->
        <body name="link3" pos="0.2 0 0">
          <!-- D_33 = 1.524 -->
          <joint name="j3" axis="0 -1 0" damping="1.524"/>
          <inertial pos="0.15 0 0" mass="0.67278287"
                    diaginertia="0.00013456 0.00511315 0.00511315"/>
          <geom type="cylinder" fromto="0 0.03 0 0 -0.03 0" size="0.03" material="joint"/>
          <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.018"/>
          <!-- link-3 tip, l3 = 0.30 -->
          <site name="flange" pos="0.3 0 0" size="0.01" rgba="0.9 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- tau_max = [50 30 30] N m; one plain motor per joint in joint order, gear 1. -->
  <actuator>
    <motor name="m1" joint="j1" ctrlrange="-50 50"/>
    <motor name="m2" joint="j2" ctrlrange="-30 30"/>
    <motor name="m3" joint="j3" ctrlrange="-30 30"/>
  </actuator>
</mujoco>
