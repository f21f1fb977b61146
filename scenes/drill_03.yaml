# Drill scene 3 (paper §VI-B): a larger, heavier impact drill (2.0 kg) on a wider and
# deeper table in front of the bimanual iiwa platform. The right hand grasps it from
# above at its handle, lifts it and reaches up and forward to a wheel hub above the
# table's far half (the chuck, the drill's +x face, pointing forward). The drill may
# slide and rotate on the table first (constraint surface `plane`: z, roll and pitch
# fixed). Its initial poses o_s are the seeds' starts (scenes/seeds/drill_03.yaml):
# uniform on the table top among those the right hand can grasp without collision.
name: drill_03
task: drill
robot:
  urdf: robots/iiwa_bimanual.urdf
  base_link: iiwa_base
  tip_link: right_hand_grasp
  home: [0.0, 0.8, 0.0, -1.2, 0.0, 1.1, 0.0]
world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.75, 1.1, 0.74]}]
      primitive_poses: [{position: [0.75, -0.25, 0.37], orientation: [0, 0, 0, 1]}]
support: table
object:
  name: drill
  # A larger drill with its battery as one box: 0.27 m long (chuck to back), 0.09 m
  # wide, 0.26 m tall; 2.0 kg. Frame at the box centre, +x towards the chuck; the centre
  # of mass is taken at the box centre.
  size: [0.27, 0.09, 0.26]
  mass: 2.0
  start: {x: 0.75, y: -0.3, theta: 0.0}   # nominal; each case starts at its seed's pose
  # Tool frame at the top of the handle, 9 cm behind the centre and 12 cm above it,
  # approaching from above (tool z = -drill z), jaws closing across the handle (tool x =
  # drill y). T_g = the drill's pose in the tool frame: a half turn about (1, 1, 0).
  grasp: {position: [0, 0.09, 0.12], orientation: [0.7071068, 0.7071068, 0, 0]}
goal:
  # Held level above the table's far half, the arm reaching up and forward.
  object_pose: {position: [0.85, -0.2, 1.2], orientation: [0, 0, 0, 1]}
constraint:
  type: plane
  margin: 0.143   # half the drill footprint's diagonal: the drill stays on the table at any heading
allowed_collisions: [[drill, table]]
