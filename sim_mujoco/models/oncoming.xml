<!-- A Vigil world composed by vigil::sim::compose_mjcf (sim_mujoco/world) from
     road.xml, car.xml and pedestrian.xml in sim_mujoco/models: edit those, not this. -->
<mujoco model="vigil_world">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002"/>
  <!-- road.xml -->

  <compiler angle="radian" autolimits="true"/>
  <option cone="elliptic" impratio="10"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <map znear="0.01" zfar="2000"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.75 0.9" rgb2="0.2 0.3 0.4"
             width="64" height="64"/>
    <material name="asphalt" rgba="0.28 0.28 0.3 1"/>
    <material name="lane_marking" rgba="0.95 0.95 0.9 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="0.3 0.2 -1"/>
    <geom name="road" type="plane" size="1000 1000 0.1" material="asphalt" contype="0" conaffinity="3" condim="3" friction="1 0 0" solref="0.035 1"/>
  </worldbody>
  <!-- car.xml, car 'ego' -->

  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="ego_chassis" pos="1.5 -15 0.35" euler="0 0 1.57079632679">
      <freejoint name="ego_root"/>
      <!-- 4.6 x 1.8 x 0.6 m, 1500 kg; centred between the axles, its centre
           0.55 m above the road (the load transfer of a saloon). -->
      <geom name="ego_body" type="box" size="2.3 0.9 0.3" pos="2.0 0 0.2" mass="1500"
            rgba="0.15 0.35 0.75 1"/>

      <!-- Rear wheels: driven (velocity actuators below). -->
      <body name="ego_wheel_rl" pos="0 0.8 0">
        <joint name="ego_spin_rl" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="ego_tyre_rl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="ego_rim_rl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="ego_wheel_rr" pos="0 -0.8 0">
        <joint name="ego_spin_rr" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="ego_tyre_rr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="ego_rim_rr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>

      <!-- Front wheels: steered knuckle (hinge about -z through the wheel
           centre) carrying a free-spinning wheel. Damping 35 N m s/rad with
           the servo's kp 400 N m/rad and ~0.66 kg m^2 about the steering
           axis is about critical (~25 rad/s): measured, a 0.3 rad step
           reaches 90 % in 0.18 s and never overshoots. -->
      <body name="ego_knuckle_fl" pos="4.0 0.8 0">
        <joint name="ego_steer_fl" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="ego_wheel_fl">
          <joint name="ego_spin_fl" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="ego_tyre_fl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="ego_rim_fl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
      <body name="ego_knuckle_fr" pos="4.0 -0.8 0">
        <joint name="ego_steer_fr" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="ego_wheel_fr">
          <joint name="ego_spin_fr" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="ego_tyre_fr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="ego_rim_fr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The box overlaps the tyres by design: never let them touch. -->
  <contact>
    <exclude body1="ego_chassis" body2="ego_wheel_rl"/>
    <exclude body1="ego_chassis" body2="ego_wheel_rr"/>
    <exclude body1="ego_chassis" body2="ego_wheel_fl"/>
    <exclude body1="ego_chassis" body2="ego_wheel_fr"/>
  </contact>

  <actuator>
    <!-- Knuckle angle targets in rad, planner sign: World::set_car_targets
         sets each to its Ackermann angle for the commanded bicycle angle. -->
    <position name="ego_steer_fl" joint="ego_steer_fl" kp="400" ctrlrange="-0.6702 0.6702"/>
    <position name="ego_steer_fr" joint="ego_steer_fr" kp="400" ctrlrange="-0.6702 0.6702"/>
    <!-- Speed target in m/s: gear = tyre radius makes the actuator's
         velocity the tread speed, so force = kv (target - r omega) is a
         tread force in N. kv 2000 N/(m/s) per wheel on ~1630 kg effective
         mass is a first-order lag of ~0.4 s, which cannot overshoot; the
         3000 N clip per wheel (3.7 m/s^2) stays inside the rear tyres'
         grip. Being proportional, it settles a little below the target
         where something drags: 0.09 % (tyre give) straight, 2 % in a
         0.6 rad turn (the front tyres' cornering force); the caller's
         outer loop closes that. -->
    <velocity name="ego_drive_rl" joint="ego_spin_rl" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
    <velocity name="ego_drive_rr" joint="ego_spin_rr" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
  </actuator>
  <!-- car.xml, car 'oncoming' -->

  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="oncoming_chassis" pos="-1.5 15 0.35" euler="0 0 -1.57079632679">
      <freejoint name="oncoming_root"/>
      <!-- 4.6 x 1.8 x 0.6 m, 1500 kg; centred between the axles, its centre
           0.55 m above the road (the load transfer of a saloon). -->
      <geom name="oncoming_body" type="box" size="2.3 0.9 0.3" pos="2.0 0 0.2" mass="1500"
            rgba="0.15 0.35 0.75 1"/>

      <!-- Rear wheels: driven (velocity actuators below). -->
      <body name="oncoming_wheel_rl" pos="0 0.8 0">
        <joint name="oncoming_spin_rl" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="oncoming_tyre_rl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="oncoming_rim_rl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="oncoming_wheel_rr" pos="0 -0.8 0">
        <joint name="oncoming_spin_rr" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="oncoming_tyre_rr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="oncoming_rim_rr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>

      <!-- Front wheels: steered knuckle (hinge about -z through the wheel
           centre) carrying a free-spinning wheel. Damping 35 N m s/rad with
           the servo's kp 400 N m/rad and ~0.66 kg m^2 about the steering
           axis is about critical (~25 rad/s): measured, a 0.3 rad step
           reaches 90 % in 0.18 s and never overshoots. -->
      <body name="oncoming_knuckle_fl" pos="4.0 0.8 0">
        <joint name="oncoming_steer_fl" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="oncoming_wheel_fl">
          <joint name="oncoming_spin_fl" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="oncoming_tyre_fl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="oncoming_rim_fl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
      <body name="oncoming_knuckle_fr" pos="4.0 -0.8 0">
        <joint name="oncoming_steer_fr" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="oncoming_wheel_fr">
          <joint name="oncoming_spin_fr" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="oncoming_tyre_fr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="oncoming_rim_fr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The box overlaps the tyres by design: never let them touch. -->
  <contact>
    <exclude body1="oncoming_chassis" body2="oncoming_wheel_rl"/>
    <exclude body1="oncoming_chassis" body2="oncoming_wheel_rr"/>
    <exclude body1="oncoming_chassis" body2="oncoming_wheel_fl"/>
    <exclude body1="oncoming_chassis" body2="oncoming_wheel_fr"/>
  </contact>

  <actuator>
    <!-- Knuckle angle targets in rad, planner sign: World::set_car_targets
         sets each to its Ackermann angle for the commanded bicycle angle. -->
    <position name="oncoming_steer_fl" joint="oncoming_steer_fl" kp="400" ctrlrange="-0.6702 0.6702"/>
    <position name="oncoming_steer_fr" joint="oncoming_steer_fr" kp="400" ctrlrange="-0.6702 0.6702"/>
    <!-- Speed target in m/s: gear = tyre radius makes the actuator's
         velocity the tread speed, so force = kv (target - r omega) is a
         tread force in N. kv 2000 N/(m/s) per wheel on ~1630 kg effective
         mass is a first-order lag of ~0.4 s, which cannot overshoot; the
         3000 N clip per wheel (3.7 m/s^2) stays inside the rear tyres'
         grip. Being proportional, it settles a little below the target
         where something drags: 0.09 % (tyre give) straight, 2 % in a
         0.6 rad turn (the front tyres' cornering force); the caller's
         outer loop closes that. -->
    <velocity name="oncoming_drive_rl" joint="oncoming_spin_rl" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
    <velocity name="oncoming_drive_rr" joint="oncoming_spin_rr" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
  </actuator>
  <worldbody>
    <geom name="marking0_0" type="box" size="150 0.06 0.002" pos="-3 0 0.002" euler="0 0 1.57079632679" material="lane_marking" contype="0" conaffinity="0"/>
    <geom name="marking1_0" type="box" size="150 0.06 0.002" pos="0 0 0.002" euler="0 0 1.57079632679" material="lane_marking" contype="0" conaffinity="0"/>
    <geom name="marking2_0" type="box" size="150 0.06 0.002" pos="3 0 0.002" euler="0 0 1.57079632679" material="lane_marking" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
