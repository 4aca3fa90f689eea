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
    <!-- The incisions drawn on the pad: 4 mm marks placed as the blade cuts (sim/cut_pad_scene.h),
         parked out of sight until used. 240 of them: 96 cm of incision. -->
    <body name="mark_000" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_001" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_002" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_003" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_004" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_005" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_006" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_007" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_008" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_009" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_010" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_011" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_012" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_013" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_014" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_015" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_016" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_017" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_018" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_019" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_020" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_021" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_022" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_023" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_024" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_025" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_026" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_027" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_028" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_029" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_030" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_031" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_032" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_033" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_034" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_035" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_036" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_037" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_038" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_039" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_040" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_041" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_042" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_043" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_044" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_045" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_046" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_047" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_048" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_049" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_050" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_051" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_052" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_053" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_054" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_055" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_056" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_057" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_058" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_059" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_060" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_061" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_062" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_063" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_064" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_065" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_066" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_067" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_068" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_069" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_070" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_071" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_072" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_073" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_074" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_075" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_076" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_077" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_078" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_079" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_080" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_081" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_082" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_083" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_084" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_085" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_086" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_087" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_088" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_089" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_090" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_091" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_092" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_093" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_094" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_095" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_096" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_097" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_098" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_099" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_100" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_101" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_102" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_103" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_104" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_105" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_106" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_107" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_108" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_109" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_110" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_111" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_112" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_113" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_114" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_115" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_116" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_117" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_118" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_119" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_120" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_121" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_122" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_123" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_124" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_125" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_126" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_127" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_128" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_129" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_130" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_131" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_132" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_133" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_134" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_135" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_136" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_137" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_138" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_139" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_140" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_141" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_142" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_143" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_144" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_145" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_146" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_147" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_148" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_149" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_150" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_151" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_152" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_153" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_154" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_155" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_156" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_157" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_158" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_159" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_160" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_161" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_162" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_163" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_164" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_165" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_166" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_167" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_168" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_169" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_170" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_171" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_172" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_173" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_174" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_175" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_176" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_177" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_178" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_179" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_180" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_181" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_182" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_183" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_184" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_185" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_186" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_187" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_188" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_189" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_190" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_191" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_192" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_193" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_194" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_195" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_196" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_197" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_198" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_199" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_200" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_201" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_202" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_203" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_204" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_205" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_206" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_207" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_208" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_209" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_210" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_211" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_212" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_213" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_214" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_215" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_216" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_217" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_218" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_219" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_220" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_221" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_222" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_223" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_224" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_225" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_226" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_227" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_228" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_229" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_230" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_231" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_232" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_233" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_234" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_235" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_236" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_237" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_238" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
    <body name="mark_239" mocap="true" pos="0 0 -1"><geom type="box" size="0.002 0.0005 0.0003" contype="0" conaffinity="0" rgba="0.45 0.08 0.08 1"/></body>
  </worldbody>
</mujoco>
