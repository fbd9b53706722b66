# The one place that sets chapter order.
format: jb-book
root: book/intro
parts:
  - caption: "Part I: From complex numbers to quaternions"
    numbered: true
    chapters:
      - file: book/01-complex-numbers
      - file: book/02-powers-of-i
      - file: book/03-complex-plane-and-rotors
      - file: book/04-quaternion-algebra
  - caption: "Part II: Rotations and interpolation"
    numbered: true
    chapters:
      - file: book/05-rotations
      - file: book/06-slerp
      - file: book/07-squad
      - file: book/08-quaternions-matrices-euler-angles
  - caption: "Part III: Beyond the article"
    numbered: true
    chapters:
      - file: book/09-the-3-sphere
      - file: book/10-why-the-half-angle
      - file: book/11-rotations-that-move
  - caption: "Appendices"
    chapters:
      - file: book/appendix-errata-and-equation-index
      - file: book/teachers-guide
  # One page per core module: book/api/<module>.md is a title and an automodule directive.
  - caption: "API reference"
    chapters:
      - file: book/api/index
      - file: book/api/complex_plane
      - file: book/api/quaternion
      - file: book/api/rotation
      - file: book/api/euler
      - file: book/api/interpolation
      - file: book/api/kinematics
      - file: book/api/hypersphere
      - file: book/api/four_dimensions
      - file: book/api/symbolic
      - file: book/api/explorables
      - file: book/api/formulas
      - file: book/api/boundary
      - file: book/api/kinds
