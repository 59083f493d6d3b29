site_name: cto
site_description: Contact-implicit trajectory optimization (Posa, Cantu & Tedrake 2014) as a command-line planner
docs_dir: docs
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
markdown_extensions:
  - tables
  - admonition
  - toc: {permalink: true}
  - pymdownx.superfences
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options: {show_source: false, members_order: source, heading_level: 2}
nav:
  - Home: index.md
  - Quickstart: quickstart.md
  - Install: install.md
  - Concepts: concepts.md
  - Commands: commands.md
  - Problem files:
      - Writing one: problem-file.md
      - Reference: reference/problem-file.md
      - Kinds: reference/kinds.md
  - Troubleshooting: troubleshooting.md
  - Result files: results.md
  - Examples:
      - Gallery: examples/index.md
      - The walker: examples/walker.md
      - Friction in 3D: examples/friction-3d.md
      - Floating bases: examples/floating-base.md
      - solo12 trots: examples/solo12.md
      - Manipulation in 3D: examples/manipulation.md
      - Passive elements: examples/passive.md
      - The runner: examples/runner.md
      - Gait terms: examples/gaits.md
  - Benchmarks:
      - Measurements: benchmarks.md
      - Where the time goes: phases.md
      - cto and crocoddyl: crocoddyl.md
      - Regression baseline: baseline.md
      - Robustness suite: suite.md
      - Test times: testing.md
  - Python API: api.md
  - Development: development.md
validation:  # with strict: a page left out of the nav, a broken link or anchor fails the build
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
