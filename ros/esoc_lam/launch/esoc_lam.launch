<!-- esoc_lam_node on the robot's topics, and optionally RViz and a bag:
       roslaunch esoc_lam esoc_lam.launch                       (live topics)
       roslaunch esoc_lam esoc_lam.launch bag:=/path/run.bag    (a recording)
     Every esoc-lam map parameter is a private parameter of the node under its
     flag name with '_' for '-' (docs/ros.md); the common ones are args here. -->
<launch>
  <arg name="cloud_topic" default="/rslidar_points"/>
  <arg name="odom_topic" default="/odom"/>
  <!-- the paper takes the heading from the TurtleBot's IMU: /mobile_base/sensors/imu_data -->
  <arg name="imu_topic" default=""/>
  <arg name="engine" default="hash"/>
  <arg name="backend" default="opencl"/>
  <arg name="range" default="5"/>
  <arg name="publish_every" default="10"/>
  <arg name="queue_size" default="4"/>
  <arg name="rviz" default="false"/>
  <arg name="bag" default=""/>
  <arg name="rate" default="1"/>

  <node pkg="esoc_lam" type="esoc_lam_node" name="esoc_lam" output="screen" required="true">
    <param name="cloud_topic" value="$(arg cloud_topic)"/>
    <param name="odom_topic" value="$(arg odom_topic)"/>
    <param name="imu_topic" value="$(arg imu_topic)"/>
    <param name="engine" value="$(arg engine)"/>
    <param name="backend" value="$(arg backend)"/>
    <param name="range" value="$(arg range)"/>
    <param name="publish_every" value="$(arg publish_every)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
  </node>

  <node if="$(eval bag != '')" pkg="rosbag" type="play" name="play" output="screen"
        args="--wait-for-subscribers -q -r $(arg rate) $(arg bag)"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find esoc_lam)/rviz/esoc_lam.rviz"/>
</launch>
