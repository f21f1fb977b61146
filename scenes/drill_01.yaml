# Drill scene 1 (paper §VI-B): an impact drill standing on a table in front of the
# bimanual iiwa platform. The right hand grasps the drill from above at its handle,
# lifts it and extends the arm to a wheel hub ahead and to the right (the drill's
# chuck, its +x face, pointing at the hub, forward). The drill may slide and rotate on
# the table first (constraint surface `plane`: z, roll and pitch fixed). Its initial
# poses o_s are the seeds' starts (scenes/seeds/drill_01.yaml): uniform on the table
# top among those the right hand can grasp without collision.
name: drill_01
task: drill
robot:
  urdf: robots/iiwa_bimanual.urdf
  base_link: iiwa_base
  tip_link: right_hand_grasp
  home: [0.0, 0.8, 0.0, -1.2, 0.0, 1.1, 0.0]
world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.7, 1.0, 0.74]}]
      primitive_poses: [{position: [0.7, -0.2, 0.37], orientation: [0, 0, 0, 1]}]
support: table
object:
  name: drill
  # Body and handle of a compact impact drill as one box: 0.25 m long (chuck to back),
  # 0.08 m wide, 0.25 m tall (battery to top); 1.8 kg. Frame at the box centre, +x
  # towards the chuck; the centre of mass is taken at the box centre.
  size: [0.25, 0.08, 0.25]
  mass: 1.8
  start: {x: 0.75, y: -0.3, theta: 0.0}   # nominal; each case starts at its seed's pose
  # Tool frame at the top of the handle, 8 cm behind the centre and 11.5 cm above it,
  # approaching from above (tool z = -drill z), jaws closing across the handle (tool x =
  # drill y). T_g = the drill's pose in the tool frame: a half turn about (1, 1, 0).
  grasp: {position: [0, 0.08, 0.115], orientation: [0.7071068, 0.7071068, 0, 0]}
goal:
  # Held level at the hub height, the arm reaching forward and to the right.
  object_pose: {position: [0.95, -0.35, 1.05], orientation: [0, 0, 0, 1]}
constraint:
  type: plane
  margin: 0.131   # half the drill footprint's diagonal: the drill stays on the table at any heading
allowed_collisions: [[drill, table]]
