<!--
  Franka Emika Panda, fictel's own model (Apache-2.0), written from published figures
  (design notes, REFERENCE.md §5):
  - kinematics: the manufacturer's modified (Craig) DH table. Every link body frame IS the
    modified-DH frame i: T_{i-1,i} = Rot_x(alpha_i) Trans_x(a_i) Rot_z(q_i) Trans_z(d_i).
    Rot_z and Trans_z commute, so each body sits at pos = Rot_x(alpha_i) (a_i, 0, d_i) =
    (a_i, -sin(alpha_i) d_i, cos(alpha_i) d_i) with orientation Rot_x(alpha_i), and its hinge
    turns about the body z axis through the body origin.
  - inertia: Gaz et al., RA-L 2019 (mass, COM in the link frame, full inertia about the COM).
    Geoms carry no mass: every moving body declares its <inertial>.
  - hand: 0.73 kg, COM 0.03 m along the flange z axis (franka_ros values), mounted at the flange
    rotated -pi/4 about z as on the real robot. The hand lives in body "tool" so that other tools
    (scalpel, probe, brace) replace that one body.
  Geometry is capsules and cylinders roughly following the Panda's shells (no meshes).
  Arm geoms have contype 2 / conaffinity 1: they touch the world and objects (contype 1) but not
  each other (the real robot's controller keeps it out of self-collision).
-->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <!-- Semi-implicit Euler at 1 kHz, the Panda's control rate. Plant faults use MuJoCo's implicit
       joint damping in Euler for the brakes; RK4 would need four times the work per step. -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <!-- Room for 75 contacts (the tool on a surface makes a few); a scene with more raises it in its
       own file. MuJoCo sizes each data's arena from these (njmax 1000 made it 40 MB, zeroed on
       every allocation: a third of a short run's time went to building the rig). -->
  <size njmax="300" nconmax="75"/>

  <default>
    <default class="panda">
      <joint type="hinge" axis="0 0 1" limited="true"/>
      <geom type="capsule" contype="2" conaffinity="1" condim="3" group="1" mass="0"
            rgba="0.95 0.95 0.95 1"/>
      <motor gear="1" ctrllimited="true"/>
      <!-- Armature: rotor inertia reflected through the gear, N^2 J_rotor. Franka does not publish
           it and Gaz et al. identify link-side parameters only, so these are order-of-magnitude
           estimates: harmonic-drive-class ratio N ~ 100 and frameless BLDC rotors of
           ~1e-5 kg m^2 (87 Nm drives, j1-4) and ~2.5e-6 kg m^2 (12 Nm drives, j5-7). -->
      <default class="panda_big">
        <joint armature="0.1"/>
        <motor ctrlrange="-87 87"/>
      </default>
      <default class="panda_small">
        <joint armature="0.025"/>
        <motor ctrlrange="-12 12"/>
      </default>
      <default class="panda_dark">
        <geom rgba="0.25 0.25 0.25 1"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance="0.1"/>
  </asset>

  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="grid"/>

    <!-- Base, welded to the world (move the arm with this body's pos/quat). Its inertia never
         enters the dynamics; MuJoCo 2.2.2 only asks a static body for a positive mass. -->
    <body name="link0" childclass="panda">
      <inertial pos="0 0 0.07" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom name="link0_col0" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.09"/>
      <geom name="link0_col1" fromto="-0.13 0 0.06 0 0 0.06" size="0.06" class="panda_dark"/>

      <body name="link1" pos="0 0 0.333">
        <inertial pos="3.875e-3 2.081e-3 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 9.117e-3 -1.39e-4 6.772e-3 1.9169e-2"/>
        <joint name="joint1" class="panda_big" range="-2.8973 2.8973"/>
        <geom name="link1_col0" fromto="0 0 -0.19 0 0 -0.06" size="0.06"/>
        <geom name="link1_col1" fromto="0 -0.06 0 0 0.06 0" size="0.06"/>

        <body name="link2" axisangle="1 0 0 -1.5707963267948966">
          <inertial pos="-3.141e-3 -2.872e-2 3.495e-3" mass="0.646926"
                    fullinertia="7.962e-3 2.811e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
          <joint name="joint2" class="panda_big" range="-1.7628 1.7628"/>
          <geom name="link2_col0" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <geom name="link2_col1" fromto="0 0 0 0 -0.19 0" size="0.06"/>

          <body name="link3" pos="0 -0.316 0" axisangle="1 0 0 1.5707963267948966">
            <inertial pos="2.7518e-2 3.9252e-2 -6.6502e-2" mass="3.228604"
                      fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
            <joint name="joint3" class="panda_big" range="-2.8973 2.8973"/>
            <geom name="link3_col0" fromto="0 0 -0.13 0 0 -0.02" size="0.06"/>
            <geom name="link3_col1" fromto="0 0 0 0.0825 0 0" size="0.055"/>

            <body name="link4" pos="0.0825 0 0" axisangle="1 0 0 1.5707963267948966">
              <inertial pos="-5.317e-2 1.04419e-1 2.7454e-2" mass="3.587895"
                        fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
              <joint name="joint4" class="panda_big" range="-3.0718 -0.0698"/>
              <geom name="link4_col0" fromto="0 0 -0.055 0 0 0.055" size="0.055"
                    class="panda_dark"/>
              <geom name="link4_col1" fromto="0 0 0 -0.0825 0.11 0" size="0.055"/>

              <body name="link5" pos="-0.0825 0.384 0" axisangle="1 0 0 -1.5707963267948966">
                <inertial pos="-1.1953e-2 4.1065e-2 -3.8437e-2" mass="1.225946"
                          fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                <joint name="joint5" class="panda_small" range="-2.8973 2.8973"/>
                <geom name="link5_col0" fromto="0 0 -0.27 0 0 -0.06" size="0.05"/>
                <geom name="link5_col1" fromto="0 0.07 -0.22 0 0.07 -0.12" size="0.035"/>

                <body name="link6" axisangle="1 0 0 1.5707963267948966">
                  <inertial pos="6.0149e-2 -1.4117e-2 -1.0517e-2" mass="1.666555"
                            fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                  <joint name="joint6" class="panda_small" range="-0.0175 3.7525"/>
                  <geom name="link6_col0" fromto="0 0 -0.05 0 0 0.05" size="0.05"
                        class="panda_dark"/>
                  <geom name="link6_col1" fromto="0 0 0 0.088 0 0" size="0.045"/>

                  <body name="link7" pos="0.088 0 0" axisangle="1 0 0 1.5707963267948966">
                    <inertial pos="1.0517e-2 -4.252e-3 6.1597e-2" mass="0.735522"
                              fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                    <joint name="joint7" class="panda_small" range="-2.8973 2.8973"/>
                    <geom name="link7_col0" fromto="0 0 -0.03 0 0 0.06" size="0.045"
                          class="panda_dark"/>
                    <geom name="link7_col1" type="cylinder" fromto="0 0 0.06 0 0 0.107"
                          size="0.04"/>
                    <!-- The DH flange frame: d = 0.107 along z7, no rotation. -->
                    <site name="flange" pos="0 0 0.107" size="0.01" rgba="1 0 0 1"/>

                    <!-- Everything mounted after the flange. Swap this body to change tool. -->
                    <body name="tool" pos="0 0 0.107" axisangle="0 0 1 -0.7853981633974483">
                      <!-- Mass and COM: franka_ros. The principal inertia is franka_ros's diagonal
                           hand inertia (not in REFERENCE.md; small next to the armature). -->
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <!-- F/T sensor frame: at the flange, aligned with the flange frame (undoes
                           the tool's -pi/4) so raw readings do not depend on the tool mount. -->
                      <site name="ft_sensor" axisangle="0 0 1 0.7853981633974483" size="0.012"
                            rgba="0 1 0 1"/>
                      <!-- Mechanical interface of the tool: the flange point, tool orientation. -->
                      <site name="tool_mount" size="0.008" rgba="0 0 1 1"/>
                      <!-- Tool centre point of the Franka hand (0.1034 m along the flange z). -->
                      <site name="ee" pos="0 0 0.1034" size="0.01" rgba="1 1 0 1"/>
                      <geom name="hand_col0" type="cylinder" fromto="0 0 0 0 0 0.02" size="0.035"
                            class="panda_dark"/>
                      <geom name="hand_col1" fromto="0 -0.075 0.04 0 0.075 0.04" size="0.03"/>
                      <geom name="finger_left_col" fromto="0 0.02 0.065 0 0.02 0.1" size="0.01"
                            class="panda_dark"/>
                      <geom name="finger_right_col" fromto="0 -0.02 0.065 0 -0.02 0.1"
                            size="0.01" class="panda_dark"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="joint1" class="panda_big"/>
    <motor name="motor2" joint="joint2" class="panda_big"/>
    <motor name="motor3" joint="joint3" class="panda_big"/>
    <motor name="motor4" joint="joint4" class="panda_big"/>
    <motor name="motor5" joint="joint5" class="panda_small"/>
    <motor name="motor6" joint="joint6" class="panda_small"/>
    <motor name="motor7" joint="joint7" class="panda_small"/>
  </actuator>

  <sensor>
    <!-- Interaction of the tool with link7, in the ft_sensor frame (see sim/arm_plant.h for the
         sign and for the external wrench derived from it). -->
    <force name="ft_force" site="ft_sensor"/>
    <torque name="ft_torque" site="ft_sensor"/>
  </sensor>
</mujoco>
