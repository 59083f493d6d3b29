# not a key path
name: friction
problem: ../../../problems/brick.yaml
grid:
  "contacts[x.friction": [0.3, 0.5]
