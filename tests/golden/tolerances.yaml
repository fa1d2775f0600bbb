# Tolerances of the golden trajectory tests: |ref - cand| <= abs + rel |ref|, first matching
# pattern wins. Runs are bit-identical for the same build on the same machine; these bounds
# leave room for a compiler's or libm's last-bit differences elsewhere, and are tight enough that
# a 5 % change of one gain is reported (tests/sim/test_golden.cc proves it).
columns:
  default: {abs: 1.0e-6, rel: 1.0e-6}
  patterns:
    "*_N": {abs: 1.0e-4, rel: 1.0e-6}     # forces: noise-seeded, amplified least-significant bits
    "*_Nm": {abs: 1.0e-5, rel: 1.0e-6}
metrics:
  default: {abs: 1.0e-6, rel: 1.0e-6}
  ignore: []
