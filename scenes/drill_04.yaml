# Drill scene 4 (paper §VI-B, where torque limits decide): a cordless impact wrench with
# its battery (3.0 kg; such tools weigh 2.5-3.5 kg) standing on a workbench in front of
# HERB. The right WAM grasps it from above at the top of its pistol grip, 8 cm behind and
# 12 cm above the centre of mass, lifts it and holds it level at a wheel hub to the right
# of the bench (the anvil, the tool's +x face, pointing forward). The WAM's joint torque
# limits (the `effort` of scenes/robots/herb.urdf, Barrett's continuous motor torques
# through the drive ratios) bind: at most of the bench the shoulder (joint 2) cannot hold
# the tool with the arm reaching out, so the lift is infeasible where the tool lies. The
# tool may slide and rotate on the bench first (constraint surface `plane`: z, roll and
# pitch fixed). Its initial poses o_s are the seeds' starts (scenes/seeds/drill_04.yaml):
# uniform on the bench among those the right hand can grasp without collision.
# `pregrasp-bench validate --torque` prints the torques at the goal and at every o_s.
name: drill_04
task: drill
robot:
  urdf: robots/herb.urdf
  base_link: herb_base
  tip_link: right_hand_grasp
  home: [0.0, 0.6, 0.0, 1.8, 0.0, 0.6, 0.0]
world:
  collision_objects:
    - id: table
      # Workbench 0.7 x 1.0 m, top at 0.74 m, near edge 0.6 m in front of the robot.
      primitives: [{type: box, dimensions: [0.7, 1.0, 0.74]}]
      primitive_poses: [{position: [0.95, -0.2, 0.37], orientation: [0, 0, 0, 1]}]
support: table
object:
  name: drill
  # Body, grip and battery as one box: 0.24 m long (anvil to back), 0.09 m wide, 0.26 m
  # tall; 3.0 kg. Frame at the box centre, +x towards the anvil; the centre of mass is
  # taken at the box centre.
  size: [0.24, 0.09, 0.26]
  mass: 3.0
  start: {x: 0.9, y: -0.3, theta: 0.0}   # nominal; each case starts at its seed's pose
  # Tool frame at the top of the grip, 8 cm behind the centre and 12 cm above it,
  # approaching from above (tool z = -drill z), jaws closing across the grip (tool x =
  # drill y). T_g = the drill's pose in the tool frame: a half turn about (1, 1, 0).
  grasp: {position: [0, 0.08, 0.12], orientation: [0.7071068, 0.7071068, 0, 0]}
goal:
  # Held level at the hub height, to the right of the bench, the anvil pointing forward.
  object_pose: {position: [0.55, -0.6, 1.0], orientation: [0, 0, 0, 1]}
constraint:
  type: plane
  margin: 0.128   # half the tool footprint's diagonal: the tool stays on the bench at any heading
allowed_collisions: [[drill, table]]
