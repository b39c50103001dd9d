<?xml version="1.0"?>
<robot name="h2_forcedist_humanoid">
  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
  <link name="h2_pelvis">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0581333" ixy="0" ixz="0" iyy="0.0346667" iyz="0" izz="0.0666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.18 0.26 0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.18 0.26 0.14"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_hip_yaw" type="revolute">
    <parent link="h2_pelvis"/>
    <child link="h2_left_hip_yaw_link"/>
    <origin xyz="0 0.09 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="120" velocity="8"/>
  </joint>
  <link name="h2_left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_hip_roll" type="revolute">
    <parent link="h2_left_hip_yaw_link"/>
    <child link="h2_left_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.436332" upper="0.785398" effort="200" velocity="8"/>
  </joint>
  <link name="h2_left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_hip_pitch" type="revolute">
    <parent link="h2_left_hip_roll_link"/>
    <child link="h2_left_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="0.785398" effort="200" velocity="8"/>
  </joint>
  <link name="h2_left_thigh">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0854" ixy="0" ixz="0" iyy="0.0854" iyz="0" izz="0.0108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.4"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_knee" type="revolute">
    <parent link="h2_left_thigh"/>
    <child link="h2_left_shin"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.61799" effort="250" velocity="10"/>
  </joint>
  <link name="h2_left_shin">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0415188" ixy="0" ixz="0" iyy="0.0415188" iyz="0" izz="0.0030375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_ankle_pitch" type="revolute">
    <parent link="h2_left_shin"/>
    <child link="h2_left_ankle_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0472" upper="0.785398" effort="150" velocity="10"/>
  </joint>
  <link name="h2_left_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000245" iyz="0" izz="0.000245"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_ankle_roll" type="revolute">
    <parent link="h2_left_ankle_link"/>
    <child link="h2_left_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="10"/>
  </joint>
  <link name="h2_left_foot">
    <inertial>
      <origin xyz="0.035 0 -0.06" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.00628"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.075 -0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.075 0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.145 -0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.145 0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_hip_yaw" type="revolute">
    <parent link="h2_pelvis"/>
    <child link="h2_right_hip_yaw_link"/>
    <origin xyz="0 -0.09 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="120" velocity="8"/>
  </joint>
  <link name="h2_right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_hip_roll" type="revolute">
    <parent link="h2_right_hip_yaw_link"/>
    <child link="h2_right_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.785398" upper="0.436332" effort="200" velocity="8"/>
  </joint>
  <link name="h2_right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_hip_pitch" type="revolute">
    <parent link="h2_right_hip_roll_link"/>
    <child link="h2_right_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="0.785398" effort="200" velocity="8"/>
  </joint>
  <link name="h2_right_thigh">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0854" ixy="0" ixz="0" iyy="0.0854" iyz="0" izz="0.0108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.4"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_knee" type="revolute">
    <parent link="h2_right_thigh"/>
    <child link="h2_right_shin"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.61799" effort="250" velocity="10"/>
  </joint>
  <link name="h2_right_shin">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0415188" ixy="0" ixz="0" iyy="0.0415188" iyz="0" izz="0.0030375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_ankle_pitch" type="revolute">
    <parent link="h2_right_shin"/>
    <child link="h2_right_ankle_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0472" upper="0.785398" effort="150" velocity="10"/>
  </joint>
  <link name="h2_right_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000245" iyz="0" izz="0.000245"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_ankle_roll" type="revolute">
    <parent link="h2_right_ankle_link"/>
    <child link="h2_right_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="100" velocity="10"/>
  </joint>
  <link name="h2_right_foot">
    <inertial>
      <origin xyz="0.035 0 -0.06" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.00628"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.22 0.12 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.075 -0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.075 0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.145 -0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.145 0.06 -0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="h2_waist_yaw" type="revolute">
    <parent link="h2_pelvis"/>
    <child link="h2_waist_yaw_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0472" upper="1.0472" effort="150" velocity="6"/>
  </joint>
  <link name="h2_waist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_waist_roll" type="revolute">
    <parent link="h2_waist_yaw_link"/>
    <child link="h2_waist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="150" velocity="6"/>
  </joint>
  <link name="h2_waist_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_waist_pitch" type="revolute">
    <parent link="h2_waist_roll_link"/>
    <child link="h2_torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.0472" effort="200" velocity="6"/>
  </joint>
  <link name="h2_torso">
    <inertial>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <mass value="13"/>
      <inertia ixx="0.2886" ixy="0" ixz="0" iyy="0.234433" iyz="0" izz="0.140833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.42"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.42"/></geometry>
    </collision>
  </link>
  <joint name="h2_neck_yaw" type="revolute">
    <parent link="h2_torso"/>
    <child link="h2_neck_link"/>
    <origin xyz="0 0 0.47" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.39626" upper="1.39626" effort="20" velocity="6"/>
  </joint>
  <link name="h2_neck_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000144" ixy="0" ixz="0" iyy="0.000144" iyz="0" izz="0.000144"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_neck_pitch" type="revolute">
    <parent link="h2_neck_link"/>
    <child link="h2_head"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.698132" upper="0.698132" effort="20" velocity="6"/>
  </joint>
  <link name="h2_head">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_shoulder_pitch" type="revolute">
    <parent link="h2_torso"/>
    <child link="h2_left_shoulder_link"/>
    <origin xyz="0 0.19 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="1.0472" effort="80" velocity="8"/>
  </joint>
  <link name="h2_left_shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000384" ixy="0" ixz="0" iyy="0.000384" iyz="0" izz="0.000384"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_shoulder_roll" type="revolute">
    <parent link="h2_left_shoulder_link"/>
    <child link="h2_left_shoulder_roll_link"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="2.79253" effort="80" velocity="8"/>
  </joint>
  <link name="h2_left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_shoulder_yaw" type="revolute">
    <parent link="h2_left_shoulder_roll_link"/>
    <child link="h2_left_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="60" velocity="8"/>
  </joint>
  <link name="h2_left_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0138667" ixy="0" ixz="0" iyy="0.0138667" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_elbow" type="revolute">
    <parent link="h2_left_upper_arm"/>
    <child link="h2_left_forearm"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.53073" upper="0" effort="60" velocity="10"/>
  </joint>
  <link name="h2_left_forearm">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0071275" ixy="0" ixz="0" iyy="0.0071275" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_wrist_yaw" type="revolute">
    <parent link="h2_left_forearm"/>
    <child link="h2_left_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="20" velocity="10"/>
  </joint>
  <link name="h2_left_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_wrist_pitch" type="revolute">
    <parent link="h2_left_wrist_yaw_link"/>
    <child link="h2_left_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.22173" upper="1.22173" effort="20" velocity="10"/>
  </joint>
  <link name="h2_left_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_wrist_roll" type="revolute">
    <parent link="h2_left_wrist_pitch_link"/>
    <child link="h2_left_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22173" upper="1.22173" effort="20" velocity="10"/>
  </joint>
  <link name="h2_left_hand">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000241667" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000541667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.09 0.07 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>
  <joint name="h2_left_finger_a" type="revolute">
    <parent link="h2_left_hand"/>
    <child link="h2_left_finger_a_link"/>
    <origin xyz="0.03 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="2"/>
  </joint>
  <link name="h2_left_finger_a_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.58e-05" ixy="0" ixz="0" iyy="1.58e-05" iyz="0" izz="1.6e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_left_finger_b" type="revolute">
    <parent link="h2_left_hand"/>
    <child link="h2_left_finger_b_link"/>
    <origin xyz="-0.03 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="2"/>
    <mimic joint="h2_left_finger_a" multiplier="1" offset="0"/>
  </joint>
  <link name="h2_left_finger_b_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.58e-05" ixy="0" ixz="0" iyy="1.58e-05" iyz="0" izz="1.6e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_shoulder_pitch" type="revolute">
    <parent link="h2_torso"/>
    <child link="h2_right_shoulder_link"/>
    <origin xyz="0 -0.19 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="1.0472" effort="80" velocity="8"/>
  </joint>
  <link name="h2_right_shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000384" ixy="0" ixz="0" iyy="0.000384" iyz="0" izz="0.000384"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_shoulder_roll" type="revolute">
    <parent link="h2_right_shoulder_link"/>
    <child link="h2_right_shoulder_roll_link"/>
    <origin xyz="0 -0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.79253" upper="0.174533" effort="80" velocity="8"/>
  </joint>
  <link name="h2_right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_shoulder_yaw" type="revolute">
    <parent link="h2_right_shoulder_roll_link"/>
    <child link="h2_right_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="60" velocity="8"/>
  </joint>
  <link name="h2_right_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0138667" ixy="0" ixz="0" iyy="0.0138667" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_elbow" type="revolute">
    <parent link="h2_right_upper_arm"/>
    <child link="h2_right_forearm"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.53073" upper="0" effort="60" velocity="10"/>
  </joint>
  <link name="h2_right_forearm">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0071275" ixy="0" ixz="0" iyy="0.0071275" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_wrist_yaw" type="revolute">
    <parent link="h2_right_forearm"/>
    <child link="h2_right_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="20" velocity="10"/>
  </joint>
  <link name="h2_right_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_wrist_pitch" type="revolute">
    <parent link="h2_right_wrist_yaw_link"/>
    <child link="h2_right_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.22173" upper="1.22173" effort="20" velocity="10"/>
  </joint>
  <link name="h2_right_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_wrist_roll" type="revolute">
    <parent link="h2_right_wrist_pitch_link"/>
    <child link="h2_right_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22173" upper="1.22173" effort="20" velocity="10"/>
  </joint>
  <link name="h2_right_hand">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000241667" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000541667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.09 0.07 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>
  <joint name="h2_right_finger_a" type="revolute">
    <parent link="h2_right_hand"/>
    <child link="h2_right_finger_a_link"/>
    <origin xyz="0.03 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="2"/>
  </joint>
  <link name="h2_right_finger_a_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.58e-05" ixy="0" ixz="0" iyy="1.58e-05" iyz="0" izz="1.6e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="h2_right_finger_b" type="revolute">
    <parent link="h2_right_hand"/>
    <child link="h2_right_finger_b_link"/>
    <origin xyz="-0.03 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="2"/>
    <mimic joint="h2_right_finger_a" multiplier="1" offset="0"/>
  </joint>
  <link name="h2_right_finger_b_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.58e-05" ixy="0" ixz="0" iyy="1.58e-05" iyz="0" izz="1.6e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <link name="h2_imu"/>
  <joint name="h2_imu_mount" type="fixed">
    <parent link="h2_torso"/>
    <child link="h2_imu"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="h2_camera"/>
  <joint name="h2_camera_mount" type="fixed">
    <parent link="h2_head"/>
    <child link="h2_camera"/>
    <origin xyz="0.08 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
