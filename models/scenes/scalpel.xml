<!--
  The scalpel experiment: two Pandas (../two_pandas.xml), a silicone skin pad (20 × 16 cm, 1 cm
  thick, its top at z = 0.10 m) on a tray at (0.54, 0) m; the left arm's hand holds the pad down
  at its far +x, +y corner, the right arm's scalpel cuts it nearer the arms. The pad, the palm and the blade are drawn here
  (mocap bodies, no collision): their contact is fictel's model (sim/cut_pad_scene.h), which
  moves them.

  The experiment's end-effectors (a hand-shaped holder, a scalpel support) are much smaller than
  the Franka hand whose geometry and mass the arms' model carries (the model is the one the
  controllers use): the Franka hands' collision capsules, 21 cm across, would meet over the pad
  where the small tools do not, so their contact with each other is excluded.
-->
<mujoco model="two-pandas-scalpel">
  <include file="../two_pandas.xml"/>
  <contact>
    <exclude body1="left_tool" body2="right_tool"/>
    <exclude body1="left_link7" body2="right_tool"/>
    <exclude body1="left_tool" body2="right_link7"/>
  </contact>
  <worldbody>
    <geom name="tray" type="box" pos="0.54 0 0.085" size="0.12 0.1 0.005" contype="0"
          conaffinity="0" rgba="0.75 0.75 0.78 1"/>
    <body name="pad" mocap="true" pos="0.54 0 0.10">
      <geom name="pad_geom" type="box" pos="0 0 -0.005" size="0.1 0.08 0.005" contype="0"
            conaffinity="0" rgba="0.93 0.75 0.68 1"/>
    </body>
    <body name="palm" mocap="true" pos="0.62 0.05 0.105">
      <geom name="palm_geom" type="box" pos="0 0 -0.005" size="0.02 0.02 0.005" contype="0"
            conaffinity="0" rgba="0.3 0.35 0.45 1"/>
    </body>
    <body name="scalpel" mocap="true" pos="0.50 -0.03 0.115">
      <geom name="blade_geom" type="box" pos="-0.012 0 -0.012" size="0.014 0.0004 0.011"
            euler="0 0.785 0" contype="0" conaffinity="0" rgba="0.85 0.87 0.9 1"/>
      <geom name="handle_geom" type="box" pos="0 0 -0.05" size="0.004 0.004 0.04" contype="0"
            conaffinity="0" rgba="0.2 0.25 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
