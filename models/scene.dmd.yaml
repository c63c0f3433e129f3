# The c4drake scene (world z up, floor z = 0), named by models/scenario.yaml.
# Contract: docs/scene.md. Robot at the origin facing +x; board slot mid-plane
# at x = 0.72; the person stands at x > 1.2 looking toward -x. The station may
# drop the `baxter` directives (with_robot=False) and move the board for
# `board_pose` (c4drake/sim/scenario.py, add_scene_models).
directives:
- add_model:
    name: baxter
    file: package://c4drake/baxter/baxter.urdf
- add_weld:
    parent: world
    child: baxter::base
    X_PC:
      translation: [0, 0, 0.93]
- add_model:
    name: table
    file: package://c4drake/connect_four/table.sdf
- add_weld:
    parent: world
    child: table::table_top
    X_PC:
      translation: [0.75, -0.1, 0.75]
- add_model:
    name: board
    file: package://c4drake/connect_four/board.sdf
- add_weld:
    parent: world
    child: board::board_base
    X_PC:
      translation: [0.72, 0, 0.75]
- add_model:
    name: feeder
    file: package://c4drake/connect_four/feeder.sdf
- add_weld:
    parent: world
    child: feeder::cradle
    X_PC:
      translation: [0.60, -0.42, 0.75]
- add_model:
    name: chips
    file: package://c4drake/connect_four/chips.sdf
# Camera optical frames (z forward, x right, y down). The robot's camera sits on a
# fixed mount at its chest, between the arm mounts, looking at the board's back
# face; the person's eye looks at the front face.
- add_frame:
    name: robot_camera_optical
    X_PF:
      base_frame: world
      translation: [0.20, 0, 1.10]
      rotation: !Rpy { deg: [-113.86, 0, -90] }
- add_frame:
    name: person_camera_optical
    X_PF:
      base_frame: world
      translation: [1.32, 0, 1.02]
      rotation: !Rpy { deg: [-104.93, 0, 90] }
