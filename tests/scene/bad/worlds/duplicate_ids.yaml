# Two objects of one id.
world:
  collision_objects:
    - id: lamp
      primitives: [{type: 2, dimensions: [0.1]}]
      primitive_poses: [{position: [1.0, -0.3, 0.9]}]
    - id: lamp
      primitives: [{type: 2, dimensions: [0.05]}]
      primitive_poses: [{position: [1.0, 0.3, 0.9]}]
