# The c4drake simulation as data, loaded by c4drake/sim/scenario.py into a typed
# Scenario (Drake's own config types) and built by c4drake.sim.station.build_station.
# Contract: docs/scene.md. Changing a camera or the renderer is an edit here.

# The models and where they stand (Baxter, table, board, feeder, chips, camera frames).
directives:
- add_directives:
    file: package://c4drake/scene.dmd.yaml

# A discrete plant. The chips' own contact settings (point stiffness, dissipation)
# are in their model files; these are the plant-wide ones. 1 ms is the largest time
# step that keeps the dropped chips in their cells (1.25 ms bounces more top-row drops
# out of the slot, 1.5 ms many); friction is regularised at 3 mm/s instead of Drake's
# 0.1 mm/s, which halves the solver's work for resting stacks; output ports are
# computed when asked, not after every step. Measurements: docs/drake.md.
plant_config:
  time_step: 0.001
  contact_model: hydroelastic_with_fallback
  discrete_contact_approximation: lagged
  penetration_allowance: 0.001
  stiction_tolerance: 0.003
  use_sampled_output_ports: false

# Render engines by name (VTK renders headless); no lights: the camera headlight.
renderers:
  vtk:
    default_clear_color: [0.93, 0.93, 0.92]

# Cameras by name (the name of the sensor's ports, e.g. robot_camera.rgb_image),
# each posed at its optical frame of the directives (z forward, x right, y down).
cameras:
  robot_camera:
    # some margin around the board for a moved one; 480 x 360 reads every bench board
    # (320 x 240 misses some in dim light), in about half the time of 640 x 480
    width: 480
    height: 360
    focal: !FovDegrees { y: 45 }
    clipping_near: 0.05
    clipping_far: 6.0
    z_near: 0.05
    z_far: 6.0
    X_PB:
      base_frame: robot_camera_optical
    renderer_name: vtk
    depth: true
  person_camera:
    # the person looks closer; 480 x 360, as the robot camera: a picture costs about
    # 45 ns a pixel before anything is drawn (docs/drake.md), and the terminal shows it
    # at most 56 characters wide
    width: 480
    height: 360
    focal: !FovDegrees { y: 34 }
    clipping_near: 0.05
    clipping_far: 6.0
    z_near: 0.05
    z_far: 6.0
    X_PB:
      base_frame: person_camera_optical
    renderer_name: vtk
    depth: true
