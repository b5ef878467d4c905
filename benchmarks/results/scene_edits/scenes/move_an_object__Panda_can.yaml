robot_state:
  joint_state:
    position:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    name:
    - panda_joint1
    - panda_joint2
    - panda_joint3
    - panda_joint4
    - panda_joint5
    - panda_joint6
    - panda_joint7
    - panda_finger_joint1
    - panda_finger_joint2
  multi_dof_joint_state:
    transforms:
    - translation:
      - 0
      - 0
      - 0
      rotation:
      - 0
      - 0
      - 0
      - 1
    wrench: []
    joint_names:
    - virtual_joint
    twist: []
robot_model_name: panda
allowed_collision_matrix:
  entry_names:
  - panda_hand
  - panda_leftfinger
  - panda_link0
  - panda_link1
  - panda_link2
  - panda_link3
  - panda_link4
  - panda_link5
  - panda_link6
  - panda_link7
  - panda_rightfinger
  entry_values:
  - - false
    - true
    - false
    - false
    - false
    - true
    - true
    - false
    - true
    - true
    - true
  - - true
    - false
    - false
    - false
    - false
    - true
    - true
    - false
    - true
    - true
    - true
  - - false
    - false
    - false
    - true
    - true
    - true
    - true
    - false
    - false
    - false
    - false
  - - false
    - false
    - true
    - false
    - true
    - true
    - true
    - false
    - false
    - false
    - false
  - - false
    - false
    - true
    - true
    - false
    - true
    - true
    - false
    - true
    - false
    - false
  - - true
    - true
    - true
    - true
    - true
    - false
    - true
    - true
    - true
    - true
    - true
  - - true
    - true
    - true
    - true
    - true
    - true
    - false
    - true
    - true
    - true
    - true
  - - false
    - false
    - false
    - false
    - false
    - true
    - true
    - false
    - true
    - false
    - false
  - - true
    - true
    - false
    - false
    - true
    - true
    - true
    - true
    - false
    - true
    - true
  - - true
    - true
    - false
    - false
    - false
    - true
    - true
    - false
    - true
    - false
    - true
  - - true
    - true
    - false
    - false
    - false
    - true
    - true
    - false
    - true
    - true
    - false
fixed_frame_transforms:
- transform:
    rotation:
    - 0
    - 0
    - 0
    - 1
    translation:
    - 0
    - 0
    - 0
  child_frame_id: world
name: ''
world:
  collision_objects:
  - id: Can1
    primitive_poses:
    - position:
      - 0.4608380884576693
      - 0.3080155146897772
      - -0.3762264457751537
      orientation:
      - 0
      - 0
      - 0.07406844364750122
      - 0.9972531602635496
    primitives:
    - type: cylinder
      dimensions:
      - 0.14
      - 0.03
  - primitive_poses:
    - position:
      - 0.5699634262116842
      - 0.1630262043531711
      - -0.4862264457751538
      orientation:
      - 0
      - 0
      - 0.07406844364750123
      - 0.9972531602635496
    id: base
    primitives:
    - type: box
      dimensions:
      - 0.7
      - 0.7
      - 0.04
  - primitive_poses:
    - orientation:
      - 0
      - 0
      - 0.07406844364750123
      - 0.9972531602635496
      position:
      - 0.9161231321706298
      - 0.2147316970054624
      - -0.1262264457751537
    id: side_back
    primitives:
    - type: box
      dimensions:
      - 0.04
      - 0.7
      - 0.7
  - id: side_cap
    primitives:
    - type: box
      dimensions:
      - 0.7
      - 0.7
      - 0.04
    primitive_poses:
    - orientation:
      - -0.0283616206065852
      - 0.3818591884381666
      - 0.068423335353746
      - 0.9212477548743235
      position:
      - 0.6688661993428116
      - 0.1777992022538258
      - 0.4237735542248464
  - primitive_poses:
    - position:
      - 0.2238037202527383
      - 0.1113207117008799
      - -0.2262264457751538
      orientation:
      - 0
      - 0
      - 0.07406844364750123
      - 0.9972531602635496
    id: side_front
    primitives:
    - type: box
      dimensions:
      - 0.04
      - 0.7
      - 0.6
  - primitives:
    - dimensions:
      - 0.7
      - 0.04
      - 0.7
      type: box
    primitive_poses:
    - position:
      - 0.6216689188639755
      - -0.1831335016057747
      - -0.1262264457751537
      orientation:
      - 0
      - 0
      - 0.07406844364750123
      - 0.9972531602635496
    id: side_left
  - id: side_right
    primitives:
    - type: box
      dimensions:
      - 0.7
      - 0.04
      - 0.7
    primitive_poses:
    - position:
      - 0.5182579335593929
      - 0.509185910312117
      - -0.1262264457751537
      orientation:
      - 0
      - 0
      - 0.07406844364750123
      - 0.9972531602635496
