# a base problem that is not there
name: friction
problem: nothing.yaml
grid:
  "contacts[*].friction": [0.3, 0.5]
