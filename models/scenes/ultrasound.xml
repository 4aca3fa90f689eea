<!--
  Ultrasound scene for `fictel run ultrasound`: the Panda (../panda.xml) at its home pose over a
  layered gelatin phantom on a table. The phantom's mechanics are sim/gel_phantom.h's (MuJoCo's
  contact model has no layered gel): its boxes here are drawn only (no collision), the table is
  solid. At home the tool centre point is at about (0.554, 0, 0.514) m; the phantom's top is at
  0.49 m, its three 2 cm layers (1x, 1/2x, 1/3x water: softest on top) down to the table at 0.43 m.
-->
<mujoco model="panda-ultrasound">
  <include file="../panda.xml"/>
  <worldbody>
    <geom name="table" type="box" pos="0.554 0 0.415" size="0.2 0.2 0.015" rgba="0.5 0.5 0.6 1"/>
    <geom name="gel_top" type="box" pos="0.554 0 0.48" size="0.1 0.12 0.01" contype="0"
          conaffinity="0" rgba="0.9 0.85 0.6 0.5"/>
    <geom name="gel_middle" type="box" pos="0.554 0 0.46" size="0.1 0.12 0.01" contype="0"
          conaffinity="0" rgba="0.9 0.75 0.5 0.6"/>
    <geom name="gel_bottom" type="box" pos="0.554 0 0.44" size="0.1 0.12 0.01" contype="0"
          conaffinity="0" rgba="0.85 0.6 0.4 0.7"/>
    <geom name="inclusion_1" type="sphere" pos="0.554 0.035 0.46" size="0.008" contype="0"
          conaffinity="0" rgba="0.6 0.2 0.3 1"/>
    <geom name="inclusion_2" type="sphere" pos="0.554 -0.04 0.48" size="0.006" contype="0"
          conaffinity="0" rgba="0.6 0.2 0.3 1"/>
  </worldbody>
</mujoco>
