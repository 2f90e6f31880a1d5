<!-- The road: a flat asphalt plane (infinite for contacts; drawn 2 km
     square, the scenarios' lanes run to +-1000 m), light, the lane-marking
     material and the tyre-road contact model. Not a template (no placeholders), so it
     also loads on its own. Lane lines are thin visual boxes the world
     builder adds along each marking polyline (sim_mujoco/world/
     mjcf_compose.cpp) with material "lane_marking".
     Contact, measured with car.xml (tests/sim):
     - friction 1 (dry asphalt; MuJoCo takes the larger of the two geoms'):
       the planner's <= 3 m/s^2 in either direction needs 0.3, braking on
       the rear wheels alone at the drive's 3.7 m/s^2 clip about 0.9;
     - elliptic friction cones: with the default pyramidal ones the rear
       wheels hopped off the road under braking (stick-slip, the forward
       acceleration read -14..+0.6 m/s^2 while the car braked at 3.7);
     - impratio 10 makes friction stiffer than the normal contact, so tyres
       creep less sideways: steady-turn yaw rate within 0.02 % of the
       bicycle model's v/L tan(phi) up to 5 m/s^2 lateral (0.06 % without);
     - solref 0.035 s on the road and the tyres (MuJoCo mixes the two, so
       both say the same): softer than the default 0.02 s, like a tyre's
       give, so a sudden steering step unloads a wheel less often; the car
       still has no suspension (see car.xml);
     - contype 0, conaffinity 3: the tyres (contype 2) and the bodies
       (contype 1) rest on it; the road itself collides with nothing. -->
<mujoco>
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
</mujoco>
