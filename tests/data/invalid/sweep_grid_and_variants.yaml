# both grid and variants
name: friction
problem: ../../../problems/brick.yaml
variants:
  - {horizon.steps: 10}
grid:
  "contacts[*].friction": [0.3, 0.5]
