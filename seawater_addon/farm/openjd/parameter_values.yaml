# Default values for `deadline bundle submit`; the submitter (or --parameter Name=Value) overrides
# them. SceneFile and SeawaterDir have none: they are the studio's paths (docs/farm.md).
parameterValues:
  - name: Frames
    value: 1-24
  - name: FramesPerTask
    value: 4
