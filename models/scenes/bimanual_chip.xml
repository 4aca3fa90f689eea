<!--
  Two Pandas (../two_pandas.xml) with a soft tactile dome on each tool and a potato chip between
  them at (0.5, 0, 0.4) m, its faces normal to y. The chip and the domes are drawn here (mocap
  bodies, no collision): their contact is fictel's model (sim/held_chip.h), which moves them.
-->
<mujoco model="two-pandas-chip">
  <include file="../two_pandas.xml"/>
  <worldbody>
    <body name="chip" mocap="true" pos="0.5 0 0.4">
      <geom name="chip_geom" type="ellipsoid" size="0.025 0.001 0.018" contype="0"
            conaffinity="0" rgba="0.95 0.8 0.35 1"/>
    </body>
    <body name="left_dome" mocap="true" pos="0.5 -0.035 0.4">
      <geom name="left_dome_geom" type="sphere" size="0.02" contype="0" conaffinity="0"
            rgba="0.9 0.9 0.95 0.6"/>
    </body>
    <body name="right_dome" mocap="true" pos="0.5 0.035 0.4">
      <geom name="right_dome_geom" type="sphere" size="0.02" contype="0" conaffinity="0"
            rgba="0.9 0.9 0.95 0.6"/>
    </body>
  </worldbody>
</mujoco>
