# The clutter of book scene 8 as a planning scene in MotionBenchMaker's form (a
# moveit_msgs/PlanningScene message as YAML; only its world is read). box_0 and mug_1 are
# given in the robot's planning frame herb_base, bottle_2 and tall_3 in the frame of the
# right arm's base, right_wam_base (fixed to herb_base at (0.15, -0.22, 1.08)), with an
# object pose at the table top (z = 0.74 - 1.08 = -0.34) and the primitive above it.
name: book_08_clutter
robot_model_name: herb
world:
  collision_objects:
    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: herb_base
      id: box_0
      type: {key: '', db: ''}
      primitives:
        - type: 1
          dimensions: [0.12, 0.16, 0.14]
      primitive_poses:
        - position: {x: 0.96, y: 0.2, z: 0.81}
          orientation: {x: 0, y: 0, z: 0.0998334, w: 0.9950042}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: herb_base
      id: mug_1
      type: {key: '', db: ''}
      primitives:
        - type: 3
          dimensions: [0.12, 0.045]   # SolidPrimitive CYLINDER: [height, radius]
      primitive_poses:
        - position: {x: 1.05, y: 0.5, z: 0.8}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: right_wam_base
      id: bottle_2
      pose:
        position: {x: 0.57, y: 0.88, z: -0.34}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      type: {key: '', db: ''}
      primitives:
        - type: 3
          dimensions: [0.26, 0.035]
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.13}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: [cap]
      subframe_poses:
        - position: {x: 0, y: 0, z: 0.26}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: right_wam_base
      id: tall_3
      pose:
        position: {x: 0.8, y: 0.17, z: -0.34}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      type: {key: '', db: ''}
      primitives:
        - type: 1
          dimensions: [0.1, 0.1, 0.3]
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.15}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
