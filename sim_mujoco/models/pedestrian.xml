<!-- One pedestrian, as a template (placeholders as in car.xml: {prefix},
     {x_m} {y_m} position on the road, {yaw_rad} = pi/2 - the planner's
     theta). A mocap body: World::step moves it kinematically along the
     unicycle4 model (math.md §2), so it has no joints and no mass. Its
     geoms do not collide: a mocap body has infinite mass and would fling a
     car it touched, whereas the planner's question is the distance, which
     tests measure. -->
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="{prefix}pedestrian" mocap="true" pos="{x_m} {y_m} 0" euler="0 0 {yaw_rad}">
      <!-- 1.7 m tall, 0.5 m across; the nose shows the walking direction (+x). -->
      <geom name="{prefix}figure" type="capsule" size="0.25 0.6" pos="0 0 0.85"
            contype="0" conaffinity="0" rgba="0.9 0.5 0.1 1"/>
      <geom name="{prefix}nose" type="box" size="0.1 0.05 0.05" pos="0.3 0 1.45"
            contype="0" conaffinity="0" rgba="0.2 0.2 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
