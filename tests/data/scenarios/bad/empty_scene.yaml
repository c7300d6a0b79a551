name: nothing
dimension: 2
dx: 0.01
duration: 1
scene: []
