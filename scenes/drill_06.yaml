# Drill scene 6 (paper §VI-B, where torque limits decide): a heavier impact wrench with
# its battery (3.3 kg) on a side bench to HERB's right. The right WAM grasps it from above
# at the top of its pistol grip (8 cm behind and 12 cm above the centre of mass) and holds
# it level in front of the robot, the anvil pointing forward. Reaching out over the side
# bench, the shoulder and the wrist (joints 2 and 6 of scenes/robots/herb.urdf, whose
# `effort` limits are Barrett's continuous torques) cannot hold the tool; close to the
# robot's side they can. The tool may slide and rotate on the bench first (constraint
# surface `plane`). Its initial poses o_s are the seeds' starts
# (scenes/seeds/drill_06.yaml): uniform on the bench among those the right hand can grasp
# without collision.
name: drill_06
task: drill
robot:
  urdf: robots/herb.urdf
  base_link: herb_base
  tip_link: right_hand_grasp
  home: [0.0, 0.6, 0.0, 1.8, 0.0, 0.6, 0.0]
world:
  collision_objects:
    - id: table
      # Side bench 0.8 x 0.6 m, top at 0.74 m, its inner edge 0.15 m beside the robot.
      primitives: [{type: box, dimensions: [0.8, 0.6, 0.74]}]
      primitive_poses: [{position: [0.7, -0.75, 0.37], orientation: [0, 0, 0, 1]}]
support: table
object:
  name: drill
  # As drill_04's impact wrench, 3.3 kg: 0.24 x 0.09 x 0.26 m, centre of mass at the box
  # centre, +x towards the anvil.
  size: [0.24, 0.09, 0.26]
  mass: 3.3
  start: {x: 0.7, y: -0.75, theta: 0.0}   # nominal; each case starts at its seed's pose
  grasp: {position: [0, 0.08, 0.12], orientation: [0.7071068, 0.7071068, 0, 0]}
goal:
  # Held level in front of the robot at 1.1 m.
  object_pose: {position: [0.6, -0.2, 1.1], orientation: [0, 0, 0, 1]}
constraint:
  type: plane
  margin: 0.128   # half the tool footprint's diagonal
allowed_collisions: [[drill, table]]
