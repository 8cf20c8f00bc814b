<library path="lib/libplanner_quadtree_nodelets">
  <class name="planner_quadtree/Planner"
         type="planner_quadtree::ros_adapter::PlannerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Quadtree planner and navigator (thesis 5.3.3-5.3.4): map (OccupancyGrid + updates, or
      OctoMap), goals (move_base_simple/goal, MoveBase action), global and local paths,
      setpoints for motor control, markers, /diagnostics.
    </description>
  </class>
  <class name="planner_quadtree/MotorControl"
         type="planner_quadtree::ros_adapter::MotorControlNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Motor control (thesis 5.3.2): setpoints to cmd_vel through trajectory generation and
      tracking; setpoint watchdog, stale or uncertain pose stop, bumper emergency stop.
    </description>
  </class>
</library>
