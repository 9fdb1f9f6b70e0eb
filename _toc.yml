format: jb-book
root: book/intro
parts:
  - caption: The quarter car (thesis chapter 2)
    chapters:
      - file: chapters/01_passive_quarter_car
  - caption: Reference
    chapters:
      - file: book/notation
      - file: book/scorecard
      - file: book/errata
      - file: book/references
