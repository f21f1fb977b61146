# A planning scene as MotionBenchMaker ships its problems: the world's collision objects
# in the robot's planning frame base_link.
name: shelf_problem
robot_model_name: mobile_arm
world:
  collision_objects:
    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: base_link
      id: Can1
      type: {key: '', db: ''}
      primitives:
        - type: 3
          dimensions: [0.12, 0.04]
      primitive_poses:
        - position: {x: 0.7, y: -0.2, z: 0.8}
          orientation: {x: 0, y: 0, z: 0.3826834, w: 0.9238795}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
    - header: {frame_id: torso}
      id: tray
      pose:
        position: {x: 0.1, y: 0, z: 0}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      primitives:
        - type: 1
          dimensions: [0.3, 0.2, 0.02]
      primitive_poses:
        - position: {x: 0, y: 0.2, z: 0}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      subframe_names: [corner]
      subframe_poses:
        - position: {x: 0.15, y: 0.1, z: 0.01}
      operation: 0
