rosbag2_bagfile_information:
  version: 5
  storage_identifier: mcap
  duration:
    nanoseconds: 700001001
  starting_time:
    nanoseconds_since_epoch: 999999999000
  message_count: 17
  topics_with_message_count:
  - topic_metadata:
      name: /tf_static
      type: tf2_msgs/msg/TFMessage
      serialization_format: cdr
      offered_qos_profiles: ''
    message_count: 1
  - topic_metadata:
      name: /odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles: ''
    message_count: 8
  - topic_metadata:
      name: /rslidar_points
      type: sensor_msgs/msg/PointCloud2
      serialization_format: cdr
      offered_qos_profiles: ''
    message_count: 8
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - split_0.mcap
  - split_1.mcap
  files:
  - path: split_0.mcap
  - path: split_1.mcap
