# Spot with its arm in the TurtleBot3 house (spotarm_mobile.srdf's planar base): from the gripper over the
# dining table (top 1 m high, centre -2.657, 2.424) to the gripper over a cafe table two rooms away (top
# 0.755 m, centre 6.359, -2.278), as a MoveIt motion-plan request. Found by demos/mobile_manipulator.
start_state:
  joint_state:
    name: [base/x, base/y, base/theta, arm_sh0, arm_sh1, arm_el0, arm_el1, arm_wr0, arm_wr1, arm_f1x]
    position: [-2.55372, 1.5219, 1.66953, 0.0255943, -1.21285, 0.550154, -1.58869, 1.48681, 2.60745, -0.359314]
goal_constraints:
  - joint_constraints:
      - joint_name: base/x
        position: 5.44271
      - joint_name: base/y
        position: -2.47326
      - joint_name: base/theta
        position: -0.276617
      - joint_name: arm_sh0
        position: -2.55727
      - joint_name: arm_sh1
        position: -3.03191
      - joint_name: arm_el0
        position: 0.953394
      - joint_name: arm_el1
        position: -2.09727
      - joint_name: arm_wr0
        position: 1.53766
      - joint_name: arm_wr1
        position: 2.67583
      - joint_name: arm_f1x
        position: -1.13511
