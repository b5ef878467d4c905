# A request for the planar three-link arm whose start lies in planar3_scene.yaml's post.
start_state:
  joint_state:
    name: [joint1, joint2, joint3]
    position: [1.57, 0.0, 0.0]
goal_constraints:
  - joint_constraints:
      - joint_name: joint1
        position: 0.6
      - joint_name: joint2
        position: 0.4
      - joint_name: joint3
        position: 0.4
