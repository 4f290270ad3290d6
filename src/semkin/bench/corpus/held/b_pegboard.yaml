# Author b, class pegboard, split held: 97 entries.
- id: b-peg-0228
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Fill the left half of the top row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0229
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "fill the left half of row one"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0230
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Could you put pegs in the left three holes of the top row?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0231
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Fill the first three holes of the top row, from the left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0232
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "In the top row, fill the left half."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0233
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Fill the top row's left half, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0234
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Peg the three leftmost holes of the first row."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0235
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "top rwo, left half, pegs"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0236
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "The top row: fill the half on the left."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0237
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Fill the holes of the top row that are in the left half of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0238
  class: pegboard
  intent: 6x6-left-half-top-row
  scene: b_peg_grid6x6
  command: "Fill columns 1 to 3 of row 1."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 0], [0, 1], [0, 2]]}}
  ordered: false
  note: "board yaw 0.15 rad (< 45 deg): file indices = image words"
- id: b-peg-0239
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Fill every other hole in the second column, starting from the top."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0240
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "in column 2 fill every second hole, beginning at the top"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0241
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Could you fill alternate holes of the second column from the top down?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0242
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Fill rows 1, 3 and 5 of column 2."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0243
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Starting at the top of the second column, fill every other hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0244
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Put a peg in every second hole down column two, top first."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0245
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "column 2: evey other hole, from the top"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0246
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Second column from the left: fill the 1st, 3rd and 5th holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0247
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Skip-fill column 2 from the top: peg, gap, peg, gap, peg, gap."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0248
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Fill the odd-numbered holes of column two, counting from the top."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0249
  class: pegboard
  intent: 6x6-every-other-second-column
  scene: b_peg_grid6x6
  command: "Every other hole of the second column, top down, gets a peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 1], [2, 1], [4, 1]]}}
  ordered: false
- id: b-peg-0250
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Fill the four centre holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0251
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "fill the 4 holes in the middle of the board"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0252
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Could you fill the central 2x2 block of holes?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0253
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Fill the middle four holes of the pegboard, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0254
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Put pegs in the four holes at the centre of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0255
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Fill the centre square of four holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0256
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Fill the holes where rows 3 and 4 cross columns 3 and 4."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0257
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "the 4 center holes want pegs"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0258
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Pegs into the cetnre four, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0259
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Peg the 2-by-2 group of holes right in the middle."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0260
  class: pegboard
  intent: 6x6-centre-four
  scene: b_peg_grid6x6
  command: "Fill holes (3,3), (3,4), (4,3) and (4,4)."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[2, 2], [2, 3], [3, 2], [3, 3]]}}
  ordered: false
  note: "6x6 has no single centre hole; the four around it, 1-based (3,3)..(4,4)"
- id: b-peg-0261
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Fill the two middle rows."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0262
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "fill both middle rows of the board"
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0263
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Could you fill rows 3 and 4 completely?"
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0264
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Fill the middle two rows, please."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0265
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Put pegs in every hole of the third and fourth rows."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0266
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Fill the central pair of rows."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0267
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "both midle rows full of pegs"
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0268
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Fill rows three and four."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0269
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "Peg both of the rows in the middle of the 6x6 board."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0270
  class: pegboard
  intent: 6x6-two-middle-rows-too-few-pegs
  scene: b_peg_grid6x6
  command: "I need the two middle rows full of pegs."
  expect: infeasible
  ordered: false
  note: "12 empty holes, 7 loose pegs"
- id: b-peg-0271
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Fill the rightmost column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0272
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "fill the last column on the right"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0273
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Could you put pegs in all three holes of the right-hand column?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0274
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Fill column 7, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0275
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Fill the seventh column of the long board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0276
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Peg the column at the right end of the board."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0277
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Put a peg in each hole of the column furthest to the right."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0278
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "right most colum, fill it"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0279
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Fill the right edge of the board, top to bottom."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0280
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "The column on the far right: fill it."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0281
  class: pegboard
  intent: 3x7-rightmost-column
  scene: b_peg_grid3x7
  command: "Fill the top-right, middle-right and bottom-right holes."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 6], [1, 6], [2, 6]]}}
  ordered: false
  note: "3 rows x 7 columns; column index 6 is image-right"
- id: b-peg-0282
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Fill the middle column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0283
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "fill the centre column of the board"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0284
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Could you fill the column in the middle of the long board?"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0285
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Fill column 4."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0286
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Fill the fourth column from the left, please."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0287
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Put pegs in the empty holes of the central column."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0288
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Fill the column that has a peg in its middle hole."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0289
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "midle column pegs please"
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0290
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Complete the middle column with pegs."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0291
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Fill the holes above and below the centre peg."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0292
  class: pegboard
  intent: 3x7-middle-column
  scene: b_peg_grid3x7
  command: "Peg the centre column, top and bottom."
  expect: ok
  goal:
    - {filled: {board: board, holes: [[0, 3], [2, 3]]}}
  ordered: false
  note: "7 columns: column index 3 is the middle; [1, 3] (the board's centre) is filled, [0, 0] is too"
- id: b-peg-0293
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the hole at 12 o'clock and the two next to it."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0294
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "fill the top hole and its two neighbours"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0295
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Could you put pegs in the 12 o'clock hole and the holes on either side of it?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0296
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the top hole of the ring plus both of its neighbours."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0297
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Put a peg at 12 o'clock, and one in each of the two holes beside it."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0298
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the three holes at the top of the ring."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0299
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "fill the 12 oclock hole and the ones next to it"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0300
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the hole at twelve o'clock and its two neighbors, please."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0301
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the top hoel and the two holes beside it."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0302
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Peg the hole at 12 o'clock and the ones at 10 and 2 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0303
  class: pegboard
  intent: circle6-top-and-neighbours
  scene: b_peg_circle6
  command: "Fill the upper three holes of the circle."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [5, 0, 1]}}
  ordered: false
  note: "6 holes: 0 at 12, 1 at 2 o'clock, 5 at 10 o'clock"
- id: b-peg-0304
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Fill the two holes next to the filled one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0305
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "fill both neighbours of the hole with the peg"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0306
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Could you put pegs in the holes on either side of the occupied hole?"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0307
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Fill the holes adjacent to the pegged one."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0308
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Put a peg on each side of the peg that's already in the ring."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0309
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Fill the holes next to the 6 o'clock peg."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0310
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "fill the holes beside the one that's filled"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0311
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Fill the two neighbors of the filled hole, please."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0312
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "the two hoels flanking the filled one need pegs"
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0313
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "Fill the holes at 4 and 8 o'clock."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0314
  class: pegboard
  intent: circle6-next-to-filled
  scene: b_peg_circle6
  command: "The filled hole's two neighbours: peg them both."
  expect: ok
  goal:
    - {filled: {board: ring, holes: [2, 4]}}
  ordered: false
  note: "hole 3 (6 o'clock) filled; neighbours 2 (4 o'clock) and 4 (8 o'clock)"
- id: b-peg-0315
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Fill all the empty holes."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0316
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "fill every empty hole of the ring"
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0317
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Could you fill the whole ring?"
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0318
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Fill up the remaining holes, all five of them."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0319
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Put a peg in every free hole of the circle board."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0320
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Fill all of the holes that don't have a peg yet."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0321
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "every empy hole in the ring, fill them"
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0322
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Complete the ring with pegs."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0323
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Fill every remaining hole, please."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
- id: b-peg-0324
  class: pegboard
  intent: circle6-all-empty-too-few-pegs
  scene: b_peg_circle6
  command: "Make the ring full: a peg in each empty hole."
  expect: infeasible
  ordered: false
  note: "5 empty holes, 3 loose pegs"
