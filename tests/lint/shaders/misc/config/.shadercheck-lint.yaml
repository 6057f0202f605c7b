# Lint configuration for this folder and below.
rules:
  float-equality: off
  pow-unclamped-base: error
