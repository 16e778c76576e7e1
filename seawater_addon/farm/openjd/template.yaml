# Seawater batch render as an Open Job Description job (AWS Deadline Cloud job bundle layout:
# this folder is the bundle; `deadline bundle submit` reads template.yaml and parameter_values.yaml).
# Docs: docs/farm.md. Each task renders a contiguous range of frames with the add-on's own CLI,
# which skips frames already written (a retried task resumes) and exits 0 (all written),
# 1 (some frames failed) or 2 (bad scene file or options): any non-zero exit fails the task.
specificationVersion: jobtemplate-2023-09
extensions:
  - TASK_CHUNKING
name: "Seawater: {{Param.JobName}}"
description: Render a seawater scene file (TOML), frames split into tasks, then verify the output.

parameterDefinitions:
  - name: JobName
    type: STRING
    default: sea render
    minLength: 1
  - name: SceneFile
    type: PATH
    objectType: FILE
    dataFlow: IN
    description: The scene file (TOML) to render; path mapping applies.
    userInterface:
      control: CHOOSE_INPUT_FILE
      label: Scene file
      fileFilters:
        - label: Seawater scene files
          patterns: ["*.toml"]
  - name: SeawaterDir
    type: PATH
    objectType: DIRECTORY
    dataFlow: NONE
    # No default: Deadline Cloud refuses a PATH default outside the bundle's folder.
    description: The seawater checkout on the workers (its Makefile makes the venv once per session).
    userInterface:
      control: CHOOSE_DIRECTORY
      label: Seawater checkout
  - name: Blender
    type: STRING
    default: "5.2"
    allowedValues: ["5.2", "5.0", "4.5"]
    description: Which supported Blender (bpy wheel) the workers render with.
  - name: Frames
    type: STRING
    default: 1-24
    minLength: 1
    description: First and last frame, A-B.
  - name: FramesPerTask
    type: INT
    default: 4
    minValue: 1
    description: Frames each task renders (one Blender start per task).
  - name: Engine
    type: STRING
    default: SCENE
    allowedValues: [SCENE, EEVEE, CYCLES]
    description: SCENE uses the scene file's [render] engine.
  - name: Samples
    type: INT
    default: 0
    minValue: 0
    maxValue: 65536
    description: Samples per pixel; 0 uses the scene file's.
  - name: Resolution
    type: STRING
    default: SCENE
    description: WxH (e.g. 1920x1080), or SCENE for the scene file's.
  - name: Format
    type: STRING
    default: SCENE
    allowedValues: [SCENE, PNG, EXR]
  - name: OutputDir
    type: PATH
    objectType: DIRECTORY
    dataFlow: OUT
    default: ./output
    description: Where the frames and seawater-manifest.json go.
    userInterface:
      control: CHOOSE_DIRECTORY
      label: Output folder

jobEnvironments:
  - name: Seawater
    description: Once per worker session, the venv of the chosen Blender and a lasting Mesa shader cache.
    script:
      actions:
        onEnter:
          command: bash
          args: ["{{Env.File.Enter}}", "{{Param.SeawaterDir}}", "{{Param.Blender}}"]
      embeddedFiles:
        - name: Enter
          type: TEXT
          data: |
            set -euo pipefail
            cd "$1"
            cache="${SEAWATER_CACHE:-$HOME/.cache/seawater}"
            make --no-print-directory venv BLENDER="$2" CACHE="$cache"
            python="$PWD/$(make --no-print-directory -s print-python BLENDER="$2")"
            # Lines an OpenJD session reads from stdout: environment variables for every task.
            echo "openjd_env: SEAWATER_PYTHON=$python"
            echo "openjd_env: MESA_SHADER_CACHE_DIR=$cache/mesa"
            echo "openjd_env: PYTHONUNBUFFERED=1"

steps:
  - name: Render
    parameterSpace:
      taskParameterDefinitions:
        - name: Frame
          type: CHUNK[INT]
          range: "{{Param.Frames}}"
          chunks:
            defaultTaskCount: "{{Param.FramesPerTask}}"
            rangeConstraint: CONTIGUOUS
    script:
      actions:
        onRun:
          command: bash
          args:
            - "{{Task.File.Run}}"
            - "{{Param.SeawaterDir}}"
            - "{{Param.SceneFile}}"
            - "{{Task.Param.Frame}}"
            - "{{Param.OutputDir}}"
            - "{{Param.Engine}}"
            - "{{Param.Samples}}"
            - "{{Param.Resolution}}"
            - "{{Param.Format}}"
      embeddedFiles:
        - name: Run
          type: TEXT
          data: |
            set -euo pipefail
            cd "$1"
            args=(render "$2" --frames "$3" --out "$4" --progress openjd)
            [ "$5" = SCENE ] || args+=(--engine "$5")
            [ "$6" = 0 ] || args+=(--samples "$6")
            [ "$7" = SCENE ] || args+=(--resolution "$7")
            [ "$8" = SCENE ] || args+=(--format "$8")
            exec "$SEAWATER_PYTHON" -m seawater_addon "${args[@]}"

  - name: Verify
    dependencies:
      - dependsOn: Render
    script:
      actions:
        onRun:
          command: bash
          args:
            - "{{Task.File.Verify}}"
            - "{{Param.SeawaterDir}}"
            - "{{Param.SceneFile}}"
            - "{{Param.Frames}}"
            - "{{Param.OutputDir}}"
            - "{{Param.Engine}}"
            - "{{Param.Format}}"
      embeddedFiles:
        - name: Verify
          type: TEXT
          data: |
            set -euo pipefail
            cd "$1"
            args=(render "$2" --frames "$3" --verify "$4")
            [ "$5" = SCENE ] || args+=(--engine "$5")
            [ "$6" = SCENE ] || args+=(--format "$6")
            exec "$SEAWATER_PYTHON" -m seawater_addon "${args[@]}"
