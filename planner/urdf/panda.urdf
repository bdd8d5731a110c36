<?xml version="1.0"?>
<!--
  Franka Emika Panda with the Franka Hand, written for showme from the published kinematic
  parameters and limits (shared/reference/panda-facts.md). Link and joint names are those of
  franka_description, which the MotionBenchMaker problems' allowed-collision matrices use.

  Kinematics: Craig's modified DH (a_{i-1}, d_i, alpha_{i-1}, theta_i). The transform from link
  i-1 to link i is Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) Rz(theta_i), so joint i's URDF origin is
  rpy = (alpha_{i-1}, 0, 0), xyz = (a_{i-1}, -d_i sin(alpha_{i-1}), d_i cos(alpha_{i-1})), axis z:
      joint  a        d      alpha   ->  xyz                     rpy
      1      0        0.333   0          0       0      0.333     0
      2      0        0      -pi/2       0       0      0        -pi/2
      3      0        0.316   pi/2       0      -0.316  0         pi/2
      4      0.0825   0       pi/2       0.0825  0      0         pi/2
      5     -0.0825   0.384  -pi/2      -0.0825  0.384  0        -pi/2
      6      0        0       pi/2       0       0      0         pi/2
      7      0.088    0       pi/2       0.088   0      0         pi/2
      flange 0        0.107   0          0       0      0.107     0      (fixed, panda_link8)
  Franka Hand on the flange rotated -pi/4 about z; fingers prismatic 0-0.04 m each along +-y of
  the hand at z = 0.0584 m; tool centre point panda_hand_tcp 0.1034 m along the hand's z.

  Collision shapes: franka_description's collision meshes (meshes/, Apache License 2.0, see
  meshes/LICENSE.txt and meshes/README.md), one per link in the link's frame (the right finger's
  turned half a turn about z). RobotModel checks each <mesh> as its convex hull, which contains
  it: the meshes are convex to within 1 mm, except link 6's, whose wrist drum and joint-7 housing
  meet in a concave corner. Link 6 is therefore two convex pieces, its mesh cut by one plane
  (meshes/link6_drum.obj, meshes/link6_housing.obj: the hulls of the two sides).
  tests/planner/test_collision_geometry.cpp cuts them and checks, link by link, that the hulls
  contain the meshes and how far they stand out.

  Dynamics (the physics world; docs/controller.md, "Physics world", says where each number comes from).
  Links 1-7 <inertial>: mass, centre of mass and the inertia about it (link axes) as identified in
      C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the
      Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
      Optimization", IEEE Robotics and Automation Letters 4(4), 4147-4154, 2019
  (the feasible parameters of its supplementary material, tables VIII and IX; the frames are those
  above). The hand and fingers are not part of that identification: their mass, centre of mass and
  inertia are Franka's Franka Hand values (0.73 kg; 0.015 kg a finger) as MuJoCo Menagerie's Panda
  carries them.
  Joint <dynamics friction>: the Coulomb level phi1/2 of the same paper's friction model
  tau_f = phi1 / (1 + exp(-phi2 (qdot + phi3))) - phi1 / (1 + exp(-phi2 phi3)), which tends to
  about +-phi1/2 once |qdot| exceeds a few 1/phi2 (0.06-0.2 rad/s); damping 0: the model has no
  viscous term.
  Fingers: <limit effort> is the Franka Hand's continuous grasping force (70 N; 140 N peak),
  <limit velocity> its speed, 0.05 m/s a finger (0.1 m/s of width), 0.04 m a finger (80 mm stroke),
  as Franka Emika's Panda datasheet (2018) gives them.
-->
<robot name="panda">
  <link name="panda_link0">
    <collision name="panda_link0_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link0.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
    <dynamics damping="0" friction="0.273075"/>
  </joint>

  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 0" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/>
    </inertial>
    <collision name="panda_link1_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link1.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.1750" effort="87"/>
    <dynamics damping="0" friction="0.43612"/>
  </joint>

  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/>
    </inertial>
    <collision name="panda_link2_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link2.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
    <dynamics damping="0" friction="0.32034"/>
  </joint>

  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/>
    </inertial>
    <collision name="panda_link3_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link3.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.1750" effort="87"/>
    <dynamics damping="0" friction="0.6397"/>
  </joint>

  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/>
    </inertial>
    <collision name="panda_link4_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link4.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
    <dynamics damping="0" friction="0.41952"/>
  </joint>

  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/>
    </inertial>
    <collision name="panda_link5_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link5.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.6100" effort="12"/>
    <dynamics damping="0" friction="0.151505"/>
  </joint>

  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/>
    </inertial>
    <collision name="panda_link6_drum_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link6_drum.obj"/></geometry>
    </collision>
    <collision name="panda_link6_housing_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link6_housing.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
    <dynamics damping="0" friction="0.282445"/>
  </joint>

  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/>
    </inertial>
    <collision name="panda_link7_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link7.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>

  <link name="panda_link8"/>

  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>

  <link name="panda_hand">
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/>
    </inertial>
    <collision name="panda_hand_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/hand.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>

  <link name="panda_hand_tcp"/>

  <!-- The fingers: not planned (RobotModel places each at half the gripper width); limits per
       finger 0-0.04 m, effort and velocity the Franka Hand's (see above). -->
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.05" effort="70"/>
  </joint>

  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
    <collision name="panda_leftfinger_hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger.obj"/></geometry>
    </collision>
  </link>

  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.05" effort="70"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>

  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" ixy="0" ixz="0" iyy="2.375e-06" iyz="0" izz="7.5e-07"/>
    </inertial>
    <collision name="panda_rightfinger_hull">
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="meshes/finger.obj"/></geometry>
    </collision>
  </link>
</robot>
