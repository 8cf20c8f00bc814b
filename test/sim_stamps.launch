<!-- Shared by test/sim_stamps_rtf*.test: the simulated robot (robot_sim on ptys, the real
     driver) at one real-time factor, without faults or cameras, and sim_stamps_check.py,
     which pairs every driver message with the simulator's record of when its reading was
     taken (sim/measured/...) and bounds the difference by max_error. -->
<launch>
  <arg name="real_time_factor"/>
  <arg name="duration"/>
  <arg name="min_real_time_factor" default="0"/>
  <arg name="max_error" default="0.02"/>
  <arg name="test_name"/>
  <!-- To see the test fail: the board-clock estimate instead of the known clock, no handoff. -->
  <arg name="board_clock_is_ros_time" default="true"/>
  <arg name="compass_handoff" default="0.05"/>
  <include file="$(dirname)/../launch/simulated_robot.launch">
    <arg name="world" value="lab"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="cameras" value="false"/>
    <arg name="paused" value="true"/>
    <arg name="duration" value="$(eval arg('duration') + 10)"/>
  </include>
  <param name="robot_driver/board_clock_is_ros_time" value="$(arg board_clock_is_ros_time)"/>
  <param name="robot_sim/compass_handoff" value="$(arg compass_handoff)"/>
  <test test-name="$(arg test_name)" pkg="fusion_bringup" type="sim_stamps_check.py"
        time-limit="120">
    <param name="duration" value="$(arg duration)"/>
    <param name="max_error" value="$(arg max_error)"/>
    <param name="min_real_time_factor" value="$(arg min_real_time_factor)"/>
    <param name="robot_description_file" value="$(find robot_driver)/config/robot.yaml"/>
  </test>
</launch>
