<!-- refit: written by `host-sim model --export-mjcf` (experiments/src/mjcf.rs); the layout is documented there. -->
<mujoco model="refit">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.0001" gravity="0 0 -9.81"/>
  <default>
    <joint armature="0" damping="0" stiffness="0" frictionloss="0" limited="false"/>
    <geom contype="0" conaffinity="0" condim="3" friction="0.8 0.005 0.0001" solref="0.02 1" solimp="0.9 0.95 0.001" rgba="0.6 0.6 0.7 1"/>
    <motor gear="1" ctrllimited="false" forcelimited="false"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" conaffinity="1" rgba="0.8 0.8 0.8 1"/>
    <body name="torso">
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide" axis="0 0 1"/>
      <joint name="root_pitch" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 0.2511" mass="10.41876" diaginertia="0.1475426 0.1475426 0.1475426"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.5022" size="0.03"/>
      <site name="imu" pos="0 0 0"/>
      <body name="left_thigh">
        <joint name="left_hip" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.18672" mass="3.86506" diaginertia="0.0284252 0.0284252 0.0284252"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.4064" size="0.02"/>
        <body name="left_calf" pos="0 0 -0.4064">
          <joint name="left_knee" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.18672" mass="3.86506" diaginertia="0.0284252 0.0284252 0.0284252"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.4064" size="0.02"/>
          <body name="left_foot" pos="0 0 -0.4064">
            <joint name="left_ankle" type="hinge" axis="0 1 0"/>
            <inertial pos="0.11451 0 -0.04393" mass="1.151" diaginertia="0.0089827 0.0089827 0.0089827"/>
            <geom name="left_sole" type="box" pos="0.050800000000000005 0 -0.0254" size="0.1016 0.04 0.0254" contype="1"/>
            <site name="left_heel" type="box" pos="-0.0508 0 -0.0508" size="0.01 0.05 0.01"/>
            <site name="left_toe" type="box" pos="0.1524 0 -0.0508" size="0.01 0.05 0.01"/>
          </body>
        </body>
      </body>
      <body name="right_thigh">
        <joint name="right_hip" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.18672" mass="3.86506" diaginertia="0.0284252 0.0284252 0.0284252"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.4064" size="0.02"/>
        <body name="right_calf" pos="0 0 -0.4064">
          <joint name="right_knee" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.18672" mass="3.86506" diaginertia="0.0284252 0.0284252 0.0284252"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.4064" size="0.02"/>
          <body name="right_foot" pos="0 0 -0.4064">
            <joint name="right_ankle" type="hinge" axis="0 1 0"/>
            <inertial pos="0.11451 0 -0.04393" mass="1.151" diaginertia="0.0089827 0.0089827 0.0089827"/>
            <geom name="right_sole" type="box" pos="0.050800000000000005 0 -0.0254" size="0.1016 0.04 0.0254" contype="1"/>
            <site name="right_heel" type="box" pos="-0.0508 0 -0.0508" size="0.01 0.05 0.01"/>
            <site name="right_toe" type="box" pos="0.1524 0 -0.0508" size="0.01 0.05 0.01"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_hip" joint="left_hip"/>
    <motor name="left_knee" joint="left_knee"/>
    <motor name="left_ankle" joint="left_ankle"/>
    <motor name="right_hip" joint="right_hip"/>
    <motor name="right_knee" joint="right_knee"/>
    <motor name="right_ankle" joint="right_ankle"/>
  </actuator>
  <sensor>
    <touch name="left_heel" site="left_heel"/>
    <touch name="left_toe" site="left_toe"/>
    <touch name="right_heel" site="right_heel"/>
    <touch name="right_toe" site="right_toe"/>
  </sensor>
</mujoco>
