# Test scene: a book on a table rotated by 90 degrees, a shelf and a lamp.
name: book_test
task: book
robot:
  urdf: ../good/tiny_arm.urdf
  base_pose: {position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}
  base_link: base
  tip_link: hand
  home: [0.1, -0.2, 0.05]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      operation: add
      pose: {position: [0.8, 0, 0], orientation: [0, 0, 0, 1]}
      primitives:
        - type: box
          dimensions: [1.2, 1.0, 0.7]
      primitive_poses:
        - position: [0, 0, 0.35]
          orientation: [0, 0, 0.7071068, 0.7071068]
    - id: shelf
      operation: 0
      primitives:
        - type: 1
          dimensions: [0.3, 0.8, 0.02]
        - type: cylinder
          dimensions: [1.2, 0.02]
      primitive_poses:
        - position: {x: 0.0, y: 0.9, z: 1.1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: [0.0, 0.9, 0.6]
    - id: lamp
      primitives:
        - {type: sphere, dimensions: [0.1]}
      primitive_poses:
        - {position: [1.0, -0.3, 0.9]}
support: table
object:
  name: book
  size: [0.24, 0.18, 0.03]
  mass: 0.6
  start: {x: 0.7, y: 0.1, theta: 0.3}
  grasp: {position: [0, 0, 0.05], orientation: [1, 0, 0, 0]}
  symmetry: 1
goal:
  object_pose: {position: [0.0, 0.9, 1.2], orientation: [0, 0, 0, 1]}
  configuration: [1.5, 0.3, 0.1]
constraint:
  type: edge
  clearance: 0.002
  edges:
    - {from: [0.4, 0.6], to: [1.2, 0.6], overhang: 0.04}
    - {from: [1.3, 0.5], to: [1.3, -0.5], overhang: 0.05}
allowed_collisions: [[book, table], [hand, book]]
---
# A second document: what it sets would be lost.
alpha: 0.9
