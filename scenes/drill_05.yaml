# Drill scene 5 (paper §VI-B, where torque limits decide): a cordless hammer drill with
# its battery (2.5 kg) standing on the workbench of drill_04 in front of HERB. The right
# WAM grasps it from above at the top of its handle, 8 cm behind and 11.5 cm above the
# centre of mass, and holds it level up in front of the right shoulder (the chuck, the
# drill's +x face, pointing forward), as for drilling into a wall above the bench. The
# WAM's joint torque limits (scenes/robots/herb.urdf) bind where the arm must reach out
# over the bench to grasp the drill; close to the robot they do not. The drill may slide
# and rotate on the bench first (constraint surface `plane`). Its initial poses o_s are
# the seeds' starts (scenes/seeds/drill_05.yaml): uniform on the bench among those the
# right hand can grasp without collision.
name: drill_05
task: drill
robot:
  urdf: robots/herb.urdf
  base_link: herb_base
  tip_link: right_hand_grasp
  home: [0.0, 0.6, 0.0, 1.8, 0.0, 0.6, 0.0]
world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.7, 1.0, 0.74]}]
      primitive_poses: [{position: [0.95, -0.2, 0.37], orientation: [0, 0, 0, 1]}]
support: table
object:
  name: drill
  # Body and handle as one box: 0.25 m long (chuck to back), 0.08 m wide, 0.25 m tall;
  # 2.5 kg. Frame at the box centre, +x towards the chuck; the centre of mass is taken at
  # the box centre.
  size: [0.25, 0.08, 0.25]
  mass: 2.5
  start: {x: 0.9, y: -0.2, theta: 0.0}   # nominal; each case starts at its seed's pose
  # Tool frame at the top of the handle, 8 cm behind the centre and 11.5 cm above it,
  # approaching from above; T_g a half turn about (1, 1, 0), as drill_01.
  grasp: {position: [0, 0.08, 0.115], orientation: [0.7071068, 0.7071068, 0, 0]}
goal:
  # Held level above the bench's near edge, in front of the right shoulder.
  object_pose: {position: [0.5, -0.3, 1.25], orientation: [0, 0, 0, 1]}
constraint:
  type: plane
  margin: 0.131   # half the drill footprint's diagonal
allowed_collisions: [[drill, table]]
