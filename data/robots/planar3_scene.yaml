# Obstacles for the planar three-link arm (MoveIt planning-scene form): two posts the arm must swing around.
world:
  collision_objects:
    - id: post_left
      primitives:
        - type: cylinder
          dimensions: [1.0, 0.25]
      primitive_poses:
        - position: [0.0, 2.0, 0.0]
          orientation: [0, 0, 0, 1]
    - id: wall_right
      primitives:
        - type: box
          dimensions: [0.3, 1.2, 1.0]
      primitive_poses:
        - position: [2.2, -0.9, 0.0]
          orientation: [0, 0, 0.3826834, 0.9238795]
