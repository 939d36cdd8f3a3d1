# Table of contents (Jupyter Book 1.x, jb-book format). Parts and folders mirror the book.
format: jb-book
root: book/intro
parts:
  - caption: "Start here"
    chapters:
      - file: book/reference/get_started
  - caption: "Chapter 3: Aerodynamics of wind turbines"
    chapters:
      - file: book/hawt/index
        sections:
          - file: book/hawt/3_1_momentum_theory_revision
          - file: book/hawt/3_10_rotor_design
          - file: book/hawt/3_11_simplified_method
          - file: book/hawt/3_12_drag_and_blade_number
          - file: book/hawt/3_13_nrel_phase_vi
      - file: book/vawt/index
        sections:
          - file: book/vawt/3_14_vertical_axis_rotors
  - caption: "Chapter 4: Mechanics and dynamics"
    chapters:
      - file: book/mechanics/index
        sections:
          - file: book/mechanics/4_3_1_basic_mechanics
      - file: book/vibrations/index
        sections:
          - file: book/vibrations/4_3_2_1_single_dof
      - file: book/beams/index
        sections:
          - file: book/beams/4_3_2_2_vibration_of_cantilevered_beams
      - file: book/loads/index
        sections:
          - file: book/loads/4_4_1_ideal_rotor_loads
      - file: book/hinge_spring/index
        sections:
          - file: book/hinge_spring/4_4_2_hinge_spring_model
  - caption: "Reference"
    chapters:
      - file: book/reference/instructors_guide
      - file: book/reference/glossary
      - file: book/reference/nomenclature
      - file: book/reference/validation
      - file: book/api/index
        sections:
          - file: book/api/hawt
          - file: book/api/vawt
          - file: book/api/mechanics
          - file: book/api/vibrations
          - file: book/api/beams
          - file: book/api/loads
          - file: book/api/hinge_spring
          - file: book/api/figures
          - file: book/api/derivations
          - file: book/api/validation
          - file: book/api/package
      - file: book/equation_index
        sections:
          - file: book/reference/test_sources
      - file: book/errata
