# An included world that includes another: refused.
world:
  file: lamp.scene
  collision_objects:
    - id: vase
      primitives: [{type: 3, dimensions: [0.3, 0.05]}]
      primitive_poses: [{position: [1.0, 0.3, 0.85]}]
