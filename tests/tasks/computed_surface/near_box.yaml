# A hand-made book scene for the two kinds of computed constraint surface
# (constraint_surface_test.cpp): corner.yaml with a box (8 x 8 x 12 cm) standing on the near
# edge in place of the mug, and the paper's surface asked for (surface: reachable). The book
# (26 cm along the edge) overlaps the box wherever its centre is within 17 cm of the box's
# centre line y = 0.2, i.e. at free coordinates (0.23, 0.57) m of the near side.
name: near_box
task: book
robot:
  urdf: ../../../scenes/robots/herb.urdf
  base_link: herb_base
  tip_link: right_hand_grasp
  home: [0.0, 0.6, 0.0, 1.8, 0.0, 0.6, 0.0]
  push_tip_links: [right_hand_grasp, left_hand_grasp]   # either hand may push the book
world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.7, 0.9, 0.74]}]
      primitive_poses: [{position: [1.0, 0.25, 0.37], orientation: [0, 0, 0, 1]}]
    - id: box
      primitives: [{type: box, dimensions: [0.08, 0.08, 0.12]}]
      primitive_poses: [{position: [0.72, 0.2, 0.8], orientation: [0, 0, 0, 1]}]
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
  start: {x: 0.8, y: 0.25, theta: 2.3}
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
  type: edge
  sides: [x_min, y_min, y_max]   # near, right and left: the far one is out of reach
  overhang: 0.085
  surface: reachable
