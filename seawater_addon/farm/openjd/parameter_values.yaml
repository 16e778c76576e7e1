# Default values for `deadline bundle submit`; the submitter (or --parameter Name=Value) overrides them.
parameterValues:
  - name: SceneFile
    value: ../../../sample_scenes/default.toml
  - name: Frames
    value: 1-24
  - name: FramesPerTask
    value: 4
