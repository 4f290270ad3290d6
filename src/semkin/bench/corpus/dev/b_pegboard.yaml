# Author b, class pegboard, split dev: 227 entries.
- id: b-peg-0001
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Fill the left column of the pegboard."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0002
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "put pegs in the left column"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0003
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Could you fill both holes on the left side of the board?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0004
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Fill column 1."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0005
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Fill the first column, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0006
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Peg the left-hand column of the little board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0007
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "fill teh left column"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0008
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Put a peg in each hole of the leftmost column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0009
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Both left holes of the 2x2 board need pegs."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0010
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Insert pegs into the top-left and bottom-left holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0011
  class: pegboard
  intent: 2x2-left-column
  scene: b_peg_grid2x2
  command: "Fill up the column on the left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 0]]}}
  ordered: false
- id: b-peg-0012
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Fill both diagonals of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0013
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "fill the two diagonals"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0014
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Could you put pegs along both diagonals of the pegboard?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0015
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Fill the diagonal from top-left to bottom-right and the one from top-right to bottom-left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0016
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Make an X with pegs across the whole board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0017
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Fill every hole on either diagonal."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0018
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Put a peg in every empty hole of both diagonals, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0019
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "both diagnoals need pegs"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0020
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Both diagonals: fill them."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0021
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Peg the main diagonal and the anti-diagonal."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0022
  class: pegboard
  intent: 4x4-both-diagonals
  scene: b_peg_grid4x4
  command: "Fill the corner-to-corner diagonals, both of them."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [1, 1], [2, 2], [3, 3], [1, 2], [3, 0]]}}
  ordered: false
  note: "[0, 3] and [2, 1] are already filled; 6 new pegs, 6 loose"
- id: b-peg-0023
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Fill the middle row."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0024
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "fill the middle row of the board"
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0025
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Could you put pegs in the centre row?"
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0026
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Fill the row in the middle, please."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0027
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Peg the middle row of the pegboard."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0028
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Put a peg in every hole of the central row."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0029
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "pegs along the middel row please"
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0030
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "fill up the center row"
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0031
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "I want the middle row filled."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0032
  class: pegboard
  intent: 4x4-middle-row-ambiguous
  scene: b_peg_grid4x4
  command: "Complete the middle row with pegs."
  expect: clarify
  ordered: false
  note: "4 rows: rows 2 and 3 are equally 'the middle'"
- id: b-peg-0033
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Fill the corners of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0034
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "put a peg in each corner"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0035
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Could you fill all four corner holes?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0036
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Fill every corner of the pegboard, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0037
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Pegs in the corners."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0038
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Put pegs into the top-left, bottom-left and bottom-right corners."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0039
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Fill the four corners."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0040
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "fill the coners"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0041
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Make sure each corner hole has a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0042
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Occupy the corner holes of the 4 by 4 board with pegs."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0043
  class: pegboard
  intent: 4x4-corners
  scene: b_peg_grid4x4
  command: "Fill the empty corners."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [3, 0], [3, 3]]}}
  ordered: false
  note: "top-right [0, 3] already filled"
- id: b-peg-0044
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Fill the column with the most empty holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0045
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "fill the column that has the most free holes"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0046
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Find the emptiest column and fill it."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0047
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Could you fill up the column that has no pegs at all?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0048
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Fill the column with the fewest pegs."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0049
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Put pegs in the column with the largest number of empty holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0050
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Fill the third column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0051
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "fill column 3 please"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0052
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Which column is completely empty? Fill that one."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0053
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "whichever colum is emptiest, fill it"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0054
  class: pegboard
  intent: 4x4-emptiest-column
  scene: b_peg_grid4x4
  command: "Fill the one column that's still totally empty."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [1, 2], [2, 2], [3, 2]]}}
  ordered: false
  note: "columns 0, 1, 3 each hold one peg; column 2 (third from the left) is empty"
- id: b-peg-0055
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Fill the holes next to the one with a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0056
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "put pegs in the holes beside the filled hole"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0057
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Fill the four holes directly around the centre."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0058
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Surround the peg that's already in the board with pegs above, below, left and right of it."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0059
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Fill the neighbours of the occupied hole (not diagonally)."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0060
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Put a peg in each hole adjacent to the filled one."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0061
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Fill the holes directly above, below, left and right of the centre hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0062
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "fill the holes next to the pegged one"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0063
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Fill the holes neighbouring the one that already has a peg in it, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0064
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "Could you fill the 4 holes that touch the sides of the middle hole?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0065
  class: pegboard
  intent: 5x5-next-to-filled
  scene: b_peg_grid5x5
  command: "the hoels bordering the pegged hole should all get a peg"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[1, 2], [2, 1], [2, 3], [3, 2]]}}
  ordered: false
  note: "'next to' read as the 4-neighbourhood (the 8-neighbourhood would need 8 pegs, only 5 lie here)"
- id: b-peg-0066
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Put a peg in the centre hole."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0067
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "fill the middle hole"
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0068
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Could you insert a peg into the center of the board?"
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0069
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Peg the centre hole, please."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0070
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Put a peg in row 3, column 3."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0071
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Fill the hole in the very middle of the 5x5 board."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0072
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Insert a peg in the central hole."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0073
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "fill the center hole of the pegboard"
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0074
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Put a peg into the midle hole."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0075
  class: pegboard
  intent: 5x5-centre-already-filled
  scene: b_peg_grid5x5
  command: "Place one peg in the hole at the centre."
  expect: infeasible
  ordered: false
  note: "the centre [2, 2] already holds a peg"
- id: b-peg-0076
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill the bottom row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0077
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "fill the last row of the board"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0078
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Could you put pegs in every hole of the bottom row?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0079
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill row 5."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0080
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill row five, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0081
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Put pegs along the lowest row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0082
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill the near row of holes, the one closest to the robot."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0083
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "botom row, all pegs"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0084
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill up the lower edge of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0085
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Each hole in the bottom row gets a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0086
  class: pegboard
  intent: 5x5-bottom-row
  scene: b_peg_grid5x5
  command: "Fill the fifth row from the top."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[4, 0], [4, 1], [4, 2], [4, 3], [4, 4]]}}
  ordered: false
  note: "5 new pegs, 5 loose"
- id: b-peg-0087
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Fill row 4."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0088
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "fill the fourth row"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0089
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Could you fill the 4th row from the top?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0090
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Fill row four of the big board, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0091
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Put pegs in every empty hole of row 4."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0092
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Fill the row that already has a peg in its fifth column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0093
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Fill the fourth row counting from the top edge."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0094
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "forth row from the top, fill it up"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0095
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Peg the whole of row 4."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0096
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Complete row number four."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0097
  class: pegboard
  intent: 8x8-row-4
  scene: b_peg_grid8x8
  command: "Fill up the 4th line of holes from the top."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 5], [3, 6], [3, 7]]}}
  ordered: false
  note: "row index 3; [3, 4] is filled; the only peg in the fifth column (index 4) is in that row"
- id: b-peg-0098
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the diagonal from the top-right corner to the bottom-left corner."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0099
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "fill the top right to bottom left diagonal"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0100
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Could you put pegs along the diagonal running from bottom-left to top-right?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0101
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the anti-diagonal."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0102
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Peg the diagonal that goes from the upper right corner down to the lower left corner."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0103
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the diagonal through the top-right corner."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0104
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the diagonal from the bottom left to the top right, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0105
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "fill the diagonal from top-rigth to bottom-left"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0106
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Put a peg in every hole on the top-right/bottom-left diagonal."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0107
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the rising diagonal (bottom-left up to top-right)."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0108
  class: pegboard
  intent: 8x8-antidiagonal
  scene: b_peg_grid8x8
  command: "Fill the diagonal going from the upper-right corner to the lower-left corner of the 8x8 board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 7], [1, 6], [2, 5], [4, 3], [5, 2], [6, 1], [7, 0]]}}
  ordered: false
  note: "[3, 4] on it is filled: 7 new pegs, 8 loose"
- id: b-peg-0109
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Fill every other hole of the top row, starting from the left corner."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0110
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "in the top row, fill every second hole starting at the top-left"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0111
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Could you fill alternate holes in the first row, beginning with the left end?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0112
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Fill the top row's columns 1, 3, 5 and 7."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0113
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Every second hole along the top row, from the top-left corner: fill them."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0114
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Put pegs in the odd-numbered holes of the top row, counting from the left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0115
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Fill every other hole in row 1, starting at the left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0116
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "top row: evry second hole from the left end"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0117
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Skip-fill the top row from the left corner: peg, gap, peg, gap and so on."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0118
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "Fill the top row in a checkerboard pattern starting with the top-left hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0119
  class: pegboard
  intent: 8x8-every-other-top-row
  scene: b_peg_grid8x8
  command: "In the first row, starting from the top-left corner, fill every alternate hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 2], [0, 4], [0, 6]]}}
  ordered: false
  note: "columns 0, 2, 4, 6 of row 0; [0, 0] is already filled"
- id: b-peg-0120
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Fill the whole border of the board."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0121
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "fill all the edge holes"
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0122
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Could you put pegs in every hole around the outside of the pegboard?"
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0123
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Fill the outer frame of holes."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0124
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Peg the entire perimeter."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0125
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Fill every hole on the four edges of the 8x8 board."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0126
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "pegs all round the boarder"
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0127
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Put a peg into each hole along the edges."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0128
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Fill the outermost holes all the way round."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0129
  class: pegboard
  intent: 8x8-border-too-few-pegs
  scene: b_peg_grid8x8
  command: "Line the whole edge of the board with pegs, please."
  expect: infeasible
  ordered: false
  note: "28 border holes, 2 filled: 26 pegs needed, 8 loose"
- id: b-peg-0130
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Fill three holes clockwise starting from the filled one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0131
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "going clockwise from the hole with the peg, fill the next three holes"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0132
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Could you put pegs in the three holes after the occupied one, clockwise?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0133
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Starting at the pegged hole, fill the next 3 holes clockwise."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0134
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Fill the 3 holes clockwise of the 12 o'clock peg."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0135
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Clockwise from the filled hole: fill three."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0136
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Put a peg in each of the three holes that follow the filled one in clockwise order."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0137
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "fill the next three holes clockwise from teh filled one"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0138
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Fill three holes going clockwise from the top hole."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0139
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "From the one that's already filled, move clockwise and fill three holes."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0140
  class: pegboard
  intent: circle8-three-cw-from-filled
  scene: b_peg_circle8
  command: "Fill holes clockwise from the peg: three of them, please."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3]}}
  ordered: false
  note: "hole 0 is filled; the next three clockwise are 1, 2, 3 (order not required)"
- id: b-peg-0141
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Fill four holes counter-clockwise starting at 9 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0142
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "starting from the 9 o'clock hole, fill 4 holes going anticlockwise"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0143
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Could you fill the hole at nine o'clock and the three after it, counterclockwise?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0144
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Fill four holes anti-clockwise from the 9 o'clock position, including that one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0145
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Put pegs in 4 holes, counter-clockwise, beginning at 9 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0146
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Counterclockwise from nine o'clock: fill four holes."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0147
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Begin at the leftmost hole of the ring and fill four holes counter-clockwise."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0148
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "9 oclock and onwards counter clockwise, four holes"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0149
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Fill 4 holes anticlockwise, starting with the one at nine o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0150
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Starting at 9 o'clock, fill four holes in the counter-clockwise direction."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0151
  class: pegboard
  intent: circle16-four-ccw-from-9
  scene: b_peg_circle16
  command: "Four pegs, counter-clockwise, the first one at 9 o'clcok."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [12, 11, 10, 9]}}
  ordered: false
  note: "16 holes: 9 o'clock = hole 12; counter-clockwise = decreasing index (towards 6 o'clock); the 9 o'clock hole itself included"
- id: b-peg-0152
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Fill the right half of the ring."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0153
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "fill the right half of the circle board"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0154
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Could you fill every empty hole on the right-hand side of the ring?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0155
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Put pegs in all the holes of the right half."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0156
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Fill the holes between 12 and 6 o'clock on the right side."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0157
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Fill the right half of the round pegboard, please."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0158
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "fill the rigth half"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0159
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Fill the half of the ring that's on the right in the picture."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0160
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Every hole on the right of the circle should get a peg."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0161
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Peg the right side of the ring."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0162
  class: pegboard
  intent: circle16-right-half
  scene: b_peg_circle16
  command: "Fill the right-hand semicircle of holes."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [1, 2, 3, 5, 6, 7]}}
  ordered: false
  note: "holes 1-7 are right of the vertical; 4 is filled, 0 and 8 (on the line) are filled: 6 new, 6 loose"
- id: b-peg-0163
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Fill the middle row of the square board."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0164
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "fill the centre row on the square pegboard"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0165
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Could you put pegs in the middle row of the 3x3 board?"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0166
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "On the square board, fill row 2."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0167
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Fill the second row of the grid board, please."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0168
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Peg the middle row of the square one."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0169
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "squre board, middle row, fill it"
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0170
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Fill the row in the middle of the square board."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0171
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "On the small square board, put a peg in each hole of the central row."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0172
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "The square pegboard: fill its middle row."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0173
  class: pegboard
  intent: square-board-middle-row
  scene: b_peg_two_boards
  command: "Fill the center row of the three-by-three board."
  expect: ok
  goal:
    - {filled: {board: square_board, holes: [[1, 0], [1, 1], [1, 2]]}}
  ordered: false
- id: b-peg-0174
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Put pegs in the round board at 2, 4 and 8 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0175
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "fill the 2 o'clock, 4 o'clock and 8 o'clock holes of the circular board"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0176
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Could you fill the holes at two, four and eight o'clock on the round board?"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0177
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "On the round board, fill the holes at 2, 4 and 8 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0178
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Round board: 2, 4, 8 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0179
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Insert pegs at the 2, 4 and 8 o'clock positions of the ring."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0180
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Put a peg in the round board's 2 o'clock hole, its 4 o'clock hole and its 8 o'clock hole."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0181
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "fill 2, 4 and 8 oclock on the round one"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0182
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Fill the holes at two, four and eight o'clock on the circle board, please."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0183
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "On the circular pegboard, peg the holes at 2 o'clock, 4 o'clock and 8 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0184
  class: pegboard
  intent: round-board-2-4-8-oclock
  scene: b_peg_two_boards
  command: "Fill the round board at 2, 4 and 8 o'cloc."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [2, 4, 8]}}
  ordered: false
  note: "12 holes: hour h = hole h"
- id: b-peg-0185
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "On the round board, fill three holes clockwise starting at 1 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0186
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "fill 3 holes going clockwise from one o'clock on the circular board"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0187
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Could you put pegs in the round board's 1 o'clock hole and the next two clockwise?"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0188
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Starting with the hole at 1 o'clock, fill three holes of the ring in the clockwise direction."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0189
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Round board: begin at one o'clock and fill three holes clockwise."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0190
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Clockwise from 1 o'clock, put a peg in three holes of the round pegboard, please."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0191
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Fill the holes at 1, 2 and 3 o'clock on the round board."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0192
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "on the round one fill three holes clockwise from 1 oclock"
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0193
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Fill three holse clockwise, starting at 1 o'clock, on the circle board."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0194
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Go round the round board clockwise from the one o'clock hole and fill three holes, that one included."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0195
  class: pegboard
  intent: round-board-three-cw-from-1
  scene: b_peg_two_boards
  command: "Put three pegs into the ring, clockwise, the first at 1 o'clock."
  expect: ok
  goal:
    - {filled: {board: round_board, holes: [1, 2, 3]}}
  ordered: false
  note: "12 holes: hour h = hole h; the 1 o'clock hole itself included"
- id: b-peg-0196
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Fill the rest of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0197
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "fill all the empty holes"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0198
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Could you fill up the remaining holes of the little pegboard?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0199
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Put a peg in every hole that is still free."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0200
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Fill every empty hole on the 2x2 board, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0201
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Complete the board with pegs."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0202
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Fill the three empty holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0203
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "fill the remaning holes"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0204
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Make the board full."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0205
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Put pegs in the top-left, top-right and bottom-left holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0206
  class: pegboard
  intent: 2x2-fill-the-rest
  scene: b_peg_grid2x2
  command: "Use the loose pegs to fill all the free holes of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [1, 0]]}}
  ordered: false
  note: "[1, 1] filled; 3 new pegs, 3 loose"
- id: b-peg-0207
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Put four pegs in the middle column of the square board."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0208
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "put 4 pegs into the centre column of the square pegboard"
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0209
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Could you place four pegs in the middle column of the 3x3 board?"
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0210
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Fill the square board's middle column with four pegs."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0211
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Square board, middle column: four pegs, please."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0212
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "I want 4 pegs in the central column of the square grid."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0213
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Insert four pegs into column 2 of the square board."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0214
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "midle column of the square board: 4 pegs in it"
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0215
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "Stick four pegs in the square board's centre column."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0216
  class: pegboard
  intent: square-middle-column-four-pegs
  scene: b_peg_two_boards
  command: "On the three-by-three board, put four pegs down the middle column."
  expect: infeasible
  ordered: false
  note: "a column of the 3x3 board has only 3 holes"
- id: b-peg-0217
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Put a peg in the hole opposite the filled one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0218
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "fill the hole across from the one with the peg"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0219
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Could you fill the hole directly opposite the occupied hole?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0220
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Peg the hole on the other side of the ring from the filled one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0221
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Fill the 6 o'clock hole."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0222
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Put one peg in the hole facing the pegged hole across the ring."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0223
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Fill the bottom hole of the ring, please."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0224
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "fill the hole oposite the filled one"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0225
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Insert a peg at six o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0226
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Fill the hole that is diametrically opposite the one that already has a peg."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
- id: b-peg-0227
  class: pegboard
  intent: circle8-opposite-filled
  scene: b_peg_circle8
  command: "Put a peg in the lowest hole of the circle."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [4]}}
  ordered: false
  note: "hole 0 (12 o'clock) filled; opposite = hole 4 (6 o'clock)"
