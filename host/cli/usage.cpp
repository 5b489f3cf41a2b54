#include "cli/commands.hpp"
#include "cli/params_flags.hpp"

namespace esoc::cli {
namespace {

const char* const kCommands = R"(usage: esoc-lam COMMAND [options]

commands:
  map       map a sequence of scans into a 3D voxel map
  simulate  write a simulated RS-16 sequence (KITTI layout)
  evaluate  score a map against the truth: error, coverage, naive baseline
  render    draw a map top-down as a PNG
  compile   build the kernels for a device and save the program binary
  devices   list the OpenCL platforms and devices

esoc-lam map --input DIR | --bag FILE --out MAP.pcd [options]
  --input DIR            KITTI sequence (velodyne/*.bin + poses.txt) or PCD
                         scans (DIR/scans/*.pcd or DIR/*.pcd) with a pose file
  --bag PATH             a ROS 1 bag, or a ROS 2 recording (a rosbag2 folder,
                         .mcap or .db3): PointCloud2 scans, each posed by the
                         Odometry interpolated at its stamp
  --cloud-topic T        default: the bag's only PointCloud2 topic
  --odom-topic T         default: the bag's only Odometry topic
  --imu-topic T          take the heading from sensor_msgs/Imu (default: none)
  --lidar-mount X,Y,Z,ROLL,PITCH,YAW   the LiDAR on base_link (m, degrees);
                         default: the bag's /tf_static (a ROS 2 one's /tf without it)
  --out MAP.pcd          the map, binary PCD (x y z float32), written atomically
  --report R.json        per-scan report: outcome, drops, voxels, latency, device times ('-': stdout)
  --trajectory FILE      the pose each scan was mapped with, one line per scan ('-': stdout)
  --mcap FILE            the run as a ROS 2 MCAP (Foxglove, ros2 bag play): the map,
                         each scan's pose, /tf, the path, per-scan /diagnostics
  --trajectory-format kitti|tum   default kitti (TUM: the scan's time, else its index)
  --frame world|lidar    map frame: world (default) or the last scan's LiDAR frame
  --backend opencl|reference   default opencl
  --device NAME          OpenCL platform or device name to match (default: first)
  --in-order             force an in-order command queue
  --onchip               build the FPGA variant of the kernels (on-chip copies)
  --binary FILE          load a precompiled program (.aocx for the FPGA, or one
                         written by esoc-lam compile) instead of the source
  --buffers device|zero-copy   zero-copy: host-visible buffers, map/unmap
                         (CL_MEM_ALLOC_HOST_PTR: no copies on the SoC's shared DDR)
  --poses FILE           pose file (default: DIR/poses.txt, DIR/poses.csv, DIR/*.csv)
  --pose-format auto|kitti|tum|csv   default auto
  --time-tolerance S     TUM pose pairing tolerance, seconds (0.05)
  --max-scans N          map only the first N scans
  --snapshot-every N     also write the map every N mapped scans ...
  --snapshot-dir DIR     ... into DIR/map_NNNNNN.pcd
  and the parameters below

esoc-lam simulate --out DIR [--scene room|street] [--seed N] [--scans N] [--realistic] [noise flags]
  writes DIR/velodyne/NNNNNN.bin, poses.txt (odometry), gt_poses.txt (truth),
  times.txt and world.txt of a simulated drive. Deterministic for a seed.
  --scene room|street    room [default]: an RS-16 0.40 m above the floor of a
                         furnished room, driven round a table (straight runs,
                         turns in place); street: a car's 64-beam LiDAR 1.73 m
                         above a street of buildings, parked cars, poles and
                         trees, 83 m at 4-10 m/s with a change of lane
  --seed N [1]  --scans N [all]  --tilt DEG [0] (room: sensor pitched down on its mount)
  --realistic            range noise 0.02, wheel scale 0.02, gyro scale 0.01,
                         gyro walk 0.002 (each overridable):
  --range-noise M [0] (sigma)  --wheel-scale F [0]  --gyro-scale F [0]
  --gyro-walk RAD_PER_S_SQRT_S [0]
  --traffic              street: a car 8 m ahead and one 10 m behind at the
                         drive's speed, six oncoming at 10 m/s (not in world.txt)
  --body                 street: the car's roof and bonnet in the scans, 0.4-2.5 m
                         from the sensor (map's --min-range or --self-box drops them)
  --elevation-error DEG [0]  the beams fire this far above the elevations the
                         sensor reports (KITTI's HDL-64E: about 0.2; see map's
                         --elevation-correction)
  --sweep-time S [0.1]   each scan is swept over S seconds centred on its time,
                         from the x axis counter-clockwise, the sensor moving
                         meanwhile (0: instantaneous; map's --deskew)
  --turn-rate RAD_PER_S [0.6]  --spin DEG [0]  room: the turns in place, and how
                         far past 90 degrees each corner's turn goes

esoc-lam evaluate MAP.pcd [--input SEQ | --bag FILE] [--out Q.json] [--world FILE] [--gt-poses FILE [--gt-calib FILE]]
  the map's error (share of points farther than --error-threshold [0.05] m from
  the true surface: SEQ/world.txt when present, else the reference cloud of the
  mapped sequence's scans placed with SEQ/gt_poses.txt or the sequence's
  poses), coverage (share of the surface the mapped scans observed with a map
  point within --coverage-radius [0.15] m), size, bounding box and spacing; the
  same for the naive baseline (the scans on the odometry, averaged on a 10 cm
  grid). The map's record (its header) gives the input, the pose file, the
  parameters and which scans were mapped; --input, --poses, --pose-format,
  --time-tolerance, --bag and its topic flags and parameter flags override it.
  A bag's --gt-poses pair by scan index (KITTI) or time (TUM). --gt-calib
  FILE: the truth is a camera's, FILE a KITTI calib.txt whose Tr: line maps
  the LiDAR into it. --row LABEL prints a table row.

esoc-lam evaluate --trajectory FILE --gt-poses FILE [--gt-calib FILE] [--out Q.json]
  a trajectory alone (a peer's, or a run's without its map) against the truth,
  pose by pose (KITTI or TUM layout, found from the file): the same ATE and RPE.

esoc-lam render MAP.pcd --out map.png [--input SEQ | --bag FILE] [--circles N] [--pixels N]
  a top-down picture: map points coloured by height (blue low, yellow high,
  with a legend), a scale bar, the trajectory (red) and the scope circle at N
  mapped poses (grey); the input and the range come from the map's record
  unless given

esoc-lam compile --out FILE [--device NAME] [capacity flags]
  builds the kernels for a device and writes the program binary, for --binary
  (for the FPGA, aoc builds the .aocx instead: board/de1soc)

esoc-lam devices
  lists every OpenCL platform and device (the names --device matches)

parameters of map, evaluate, render, compile and esoc-fpga-model [defaults]; a
flag the chosen engine does not use is an error:
)";

}  // namespace

std::string usage() { return kCommands + params_usage(); }

}  // namespace esoc::cli
