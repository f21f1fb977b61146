# Book scene 8 (scenes/book_08.yaml) with its clutter as triangle meshes in a MoveIt .scene
# file: the box and the tall box as closed 12-triangle boxes, the mug and the bottle as
# closed 24-sided prisms of the cylinders' radius and height, at the poses of
# worlds/book_08_clutter.scene. They take part in the exact collision check (FCL BVH models)
# and in CHOMP's distance field as the signed distance of a closed mesh.
name: book_08_mesh
task: book
robot:
  urdf: ../robots/herb.urdf
  base_link: herb_base
  tip_link: right_hand_grasp
  home: [0.0, 0.6, 0.0, 1.8, 0.0, 0.6, 0.0]
  push_tip_links: [right_hand_grasp, left_hand_grasp]   # either hand may push the book
world:
  file: worlds/book_08_clutter_mesh.scene
  offset: {position: [1.0, 0.25, 0.74]}   # the table top's centre
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.7, 0.9, 0.74]}]
      primitive_poses: [{position: [1.0, 0.25, 0.37], orientation: [0, 0, 0, 1]}]
    - id: shelf
      primitives:
        - {type: box, dimensions: [0.5, 0.3, 0.83]}    # cabinet below the slot row
        - {type: box, dimensions: [0.5, 0.3, 0.03]}    # top board
        - {type: box, dimensions: [0.5, 0.02, 0.32]}   # back panel
        - {type: box, dimensions: [0.02, 0.3, 0.32]}   # left side
        - {type: box, dimensions: [0.02, 0.3, 0.32]}   # right side
        - {type: box, dimensions: [0.2, 0.26, 0.28]}   # books left of the slot
        - {type: box, dimensions: [0.19, 0.26, 0.28]}  # books right of the slot
      primitive_poses:
        - {position: [0.6, -0.85, 0.415]}
        - {position: [0.6, -0.85, 1.165]}
        - {position: [0.6, -0.99, 0.99]}
        - {position: [0.36, -0.85, 0.99]}
        - {position: [0.84, -0.85, 0.99]}
        - {position: [0.47, -0.85, 0.97]}
        - {position: [0.735, -0.85, 0.97]}
support: table
object:
  name: book
  size: [0.26, 0.22, 0.03]
  mass: 0.8
  start: {x: 0.77, y: 0.42, theta: 2.5}
  # Tool frame 3 cm inside the spine, approaching along -y of the book, fingers
  # closing across its thickness. T_g = the book's pose in the tool frame.
  grasp: {position: [0, 0, 0.08], orientation: [-0.5, 0.5, -0.5, 0.5]}
goal:
  # Standing in the slot, spine out (+y), 8 cm proud of the shelf front. The transport
  # ends 12 cm out along +y, the book aligned with the slot and clear of the shelved
  # books; a straight insertion (the same for every run) slides it in.
  object_pose: {position: [0.6, -0.73, 0.963], orientation: [0, -0.7071068, 0, 0.7071068]}
  approach: {direction: [0, 1, 0], distance: 0.12}
constraint:
  # Computed from the robot: every pose along the table's sides (all four by default) at
  # which the right hand grasps the book, 8.5 cm overhanging, spine outward.
  type: edge
  overhang: 0.085
