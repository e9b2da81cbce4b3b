# A small design study (docs/sweep.md): the default fishhook at three roll stiffnesses and four
# speeds, 12 cases of a few milliseconds each. The README's sweep examples run it.
name: ks_speed
description: "Ks and speed"
base: ../fishhook.yaml
vary:
  vehicle.ks_scale: [0.6, 1.0, 1.4]
  speed_kmh: {from: 60, to: 90, step: 10}
