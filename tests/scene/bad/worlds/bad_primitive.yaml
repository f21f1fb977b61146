# A planning scene whose object is a cone.
name: lamp_and_cone
world:
  collision_objects:
    - header: {frame_id: base}
      id: lamp
      primitives: [{type: 2, dimensions: [0.1]}]
      primitive_poses: [{position: {x: 1.0, y: -0.3, z: 0.8}}]
      operation: 0
    - header: {frame_id: base}
      id: cone
      primitives:
        - type: 4
          dimensions: [0.2, 0.05]
      primitive_poses: [{position: {x: 1.0, y: 0.3, z: 0.8}}]
      operation: 0
