# A query for the planar three-link arm among planar3_scene.yaml's obstacles (MoveIt motion-plan request
# form): swing from one side of the post to the other.
start_state:
  joint_state:
    name: [joint1, joint2, joint3]
    position: [2.6, 0.4, 0.4]
goal_constraints:
  - joint_constraints:
      - joint_name: joint1
        position: 0.6
      - joint_name: joint2
        position: 0.4
      - joint_name: joint3
        position: 0.4
