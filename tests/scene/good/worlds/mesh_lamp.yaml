# A lamp base as an inline mesh and a shade as a mesh file, in a planning-scene world.
world:
  collision_objects:
    - id: lamp
      header: {frame_id: world}
      meshes:
        - vertices:
            - {x: -0.05, y: -0.05, z: -0.05}
            - {x: 0.05, y: -0.05, z: -0.05}
            - {x: -0.05, y: 0.05, z: -0.05}
            - {x: 0.05, y: 0.05, z: -0.05}
            - {x: -0.05, y: -0.05, z: 0.05}
            - {x: 0.05, y: -0.05, z: 0.05}
            - {x: -0.05, y: 0.05, z: 0.05}
            - {x: 0.05, y: 0.05, z: 0.05}
          triangles:
            - {vertex_indices: [0, 2, 3]}
            - {vertex_indices: [0, 3, 1]}
            - {vertex_indices: [0, 1, 5]}
            - {vertex_indices: [0, 5, 4]}
            - {vertex_indices: [2, 6, 7]}
            - {vertex_indices: [2, 7, 3]}
            - {vertex_indices: [0, 4, 6]}
            - {vertex_indices: [0, 6, 2]}
            - {vertex_indices: [1, 3, 7]}
            - {vertex_indices: [1, 7, 5]}
            - {vertex_indices: [4, 5, 7]}
            - {vertex_indices: [4, 7, 6]}
        - resource: package://lamp_description/meshes/cube_10cm.stl
          dimensions: [2, 1, 0.5]
      mesh_poses:
        - {position: [1, -0.3, 0.85]}
        - {position: [1, -0.3, 1.0], orientation: [0, 0, 0.7071068, 0.7071068]}
