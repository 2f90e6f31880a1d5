<!-- One car, as a template: sim_mujoco/world/mjcf_compose.cpp instantiates it
     once per car, replacing
       {prefix}          the car's name prefix ("ego_"), so that several cars
                         share one model without name clashes;
       {x_m} {y_m}       rear-axle midpoint on the road (m);
       {yaw_rad}         heading of the chassis +x axis from world +x,
                         counter-clockwise (= pi/2 - the planner's theta).
     Why it is built this way (planner/dynamics/bicycle6.hpp, math.md §2):
     - The body frame sits at the rear-axle midpoint, +x forward: that is the
       bicycle model's reference point, the one point whose velocity points
       along the heading, so car_state reads p and theta straight off qpos.
     - Wheelbase 4.0 m (front knuckles at x = 4.0), the planner's L.
     - Steering hinges turn about -z, so a positive angle turns right, as the
       planner's phi does. World::set_car_targets turns the bicycle angle
       phi into Ackermann knuckle angles (world/ackermann.hpp); the hinge
       range 0.6702 rad is the inner knuckle's angle at phi = 0.6 rad, the
       planner's limit (scenarios.md), so the car reaches |phi| <= 0.6.
     - Tyres are spheres (one contact point under the wheel centre, smooth
       rolling, no torque about the steering axis); cylinders are for looks.
       A sphere sticks out 0.25 m beyond the body's side, which no tyre
       does, so tyres touch the road only (contype 2 against the road's
       conaffinity; road.xml) and cars meet body to body.
     - MuJoCo 2.2.2: no implicitfast, no joint actuatorfrcrange, so drive
       force is clipped on the actuator (forcerange), damping is on joints
       (which Euler integrates implicitly).
     - No suspension: a rigid chassis on four point contacts (tyre-road
       contact model in road.xml). Steering at up to 1 rad/s keeps all four
       tyres on the road (measured up to 0.6 rad at 3 m/s and 0.2 rad at
       10 m/s); a 2 rad/s sweep at 5 m/s to 0.45 rad unloads a wheel for a
       few milliseconds. -->
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="{prefix}chassis" pos="{x_m} {y_m} 0.35" euler="0 0 {yaw_rad}">
      <freejoint name="{prefix}root"/>
      <!-- 4.6 x 1.8 x 0.6 m, 1500 kg; centred between the axles, its centre
           0.55 m above the road (the load transfer of a saloon). -->
      <geom name="{prefix}body" type="box" size="2.3 0.9 0.3" pos="2.0 0 0.2" mass="1500"
            rgba="0.15 0.35 0.75 1"/>

      <!-- Rear wheels: driven (velocity actuators below). -->
      <body name="{prefix}wheel_rl" pos="0 0.8 0">
        <joint name="{prefix}spin_rl" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="{prefix}tyre_rl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="{prefix}rim_rl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="{prefix}wheel_rr" pos="0 -0.8 0">
        <joint name="{prefix}spin_rr" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
        <geom name="{prefix}tyre_rr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
        <geom name="{prefix}rim_rr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
              contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>

      <!-- Front wheels: steered knuckle (hinge about -z through the wheel
           centre) carrying a free-spinning wheel. Damping 35 N m s/rad with
           the servo's kp 400 N m/rad and ~0.66 kg m^2 about the steering
           axis is about critical (~25 rad/s): measured, a 0.3 rad step
           reaches 90 % in 0.18 s and never overshoots. -->
      <body name="{prefix}knuckle_fl" pos="4.0 0.8 0">
        <joint name="{prefix}steer_fl" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="{prefix}wheel_fl">
          <joint name="{prefix}spin_fl" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="{prefix}tyre_fl" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="{prefix}rim_fl" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
      <body name="{prefix}knuckle_fr" pos="4.0 -0.8 0">
        <joint name="{prefix}steer_fr" type="hinge" axis="0 0 -1" range="-0.6702 0.6702" damping="35"/>
        <inertial pos="0 0 0" mass="5" diaginertia="0.05 0.05 0.05"/>
        <body name="{prefix}wheel_fr">
          <joint name="{prefix}spin_fr" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="20" diaginertia="0.6125 1.225 0.6125"/>
          <geom name="{prefix}tyre_fr" type="sphere" size="0.35" group="3" contype="2" conaffinity="0" condim="3" friction="1 0 0" solref="0.035 1"/>
          <geom name="{prefix}rim_fr" type="cylinder" size="0.35 0.11" zaxis="0 1 0"
                contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- The box overlaps the tyres by design: never let them touch. -->
  <contact>
    <exclude body1="{prefix}chassis" body2="{prefix}wheel_rl"/>
    <exclude body1="{prefix}chassis" body2="{prefix}wheel_rr"/>
    <exclude body1="{prefix}chassis" body2="{prefix}wheel_fl"/>
    <exclude body1="{prefix}chassis" body2="{prefix}wheel_fr"/>
  </contact>

  <actuator>
    <!-- Knuckle angle targets in rad, planner sign: World::set_car_targets
         sets each to its Ackermann angle for the commanded bicycle angle. -->
    <position name="{prefix}steer_fl" joint="{prefix}steer_fl" kp="400" ctrlrange="-0.6702 0.6702"/>
    <position name="{prefix}steer_fr" joint="{prefix}steer_fr" kp="400" ctrlrange="-0.6702 0.6702"/>
    <!-- Speed target in m/s: gear = tyre radius makes the actuator's
         velocity the tread speed, so force = kv (target - r omega) is a
         tread force in N. kv 2000 N/(m/s) per wheel on ~1630 kg effective
         mass is a first-order lag of ~0.4 s, which cannot overshoot; the
         3000 N clip per wheel (3.7 m/s^2) stays inside the rear tyres'
         grip. Being proportional, it settles a little below the target
         where something drags: 0.09 % (tyre give) straight, 2 % in a
         0.6 rad turn (the front tyres' cornering force); the caller's
         outer loop closes that. -->
    <velocity name="{prefix}drive_rl" joint="{prefix}spin_rl" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
    <velocity name="{prefix}drive_rr" joint="{prefix}spin_rr" gear="0.35" kv="2000"
              forcerange="-3000 3000" ctrlrange="-5 15"/>
  </actuator>
</mujoco>
