<!-- The robot's URDF, generated from its robot.yaml by scripts/robot_urdf.py, as the
     robot_description parameter, and robot_state_publisher, which publishes from it the
     static transforms of every sensor and, from the joint_states the driver (or the
     simulator's direct mode) publishes, the turrets' and wheels' transforms.
       robot_file:=FILE     the robot's layout (config/robot.yaml)
       frame_prefix:=P      prepended to every link and joint name, as the driver's
                            ~frame_prefix (e.g. robot1/) -->
<launch>
  <arg name="robot_file" default="$(find robot_driver)/config/robot.yaml"/>
  <arg name="frame_prefix" default=""/>
  <param name="robot_description"
         command="$(find robot_driver)/scripts/robot_urdf.py $(arg robot_file) --prefix=$(arg frame_prefix)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
