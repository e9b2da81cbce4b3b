name: explicit_key
maneuver:
  ? type:	:
