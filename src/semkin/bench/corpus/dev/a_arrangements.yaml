# Corpus author a, class arrangements, split dev: hand-written commands, see ../README.md.

- id: a-arr-0001
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Stack all the cubes into one tower, biggest at the bottom."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0002
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "build a tower of every block, largest first"
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0003
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Could you make a single stack of the four cubes, from the biggest at the bottom to the smallest on top?"
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0004
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Stack the cubes by size, the largest one at the base."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0005
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Make a tower out of all four blocks with the big one on the bottom and the tiny one on top."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0006
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Please pile up every cube, biggest first, smallest last."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0007
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Tower: all cubes, sorted by size, big to small going up."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0008
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Build one tower with all the blocks, biggest-first."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0009
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Stack the four cubes so that each one sits on a bigger one."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0010
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Can you stack all teh cubes, largest at the bottom?"
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0011
  class: arrangements
  intent: tower-all-biggest-first
  scene: a_blocks_04
  command: "Put the cubes in a tower ordered by size, the largest lowest."
  expect: ok
  goal:
    - {stacked: [red_cube, blue_cube, green_cube, yellow_cube]}
  ordered: false
  note: "sizes: red 4.5, blue 4, green 3.5, yellow 3 cm; the cylinder is not a cube"
- id: a-arr-0012
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Build a tower: red cube at the bottom, then green, then yellow on top."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0013
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "stack green on red and yellow on green"
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0014
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Could you put the green cube on the red one and then the yellow cube on the green one?"
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0015
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Make a stack of red, green and yellow blocks, red first."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0016
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Please stack the yellow block on the green block after putting the green block on the red block."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0017
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Red at the base, green in the middle, yellow at the top: build that tower."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0018
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Put the green cube on top of the red cube, and then the yellow one on top of both."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0019
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Tower of three: red, green, yellow, from the bottom up."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0020
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Stack the red, green and yellow cubes with red at the bottom and yellow on top"
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0021
  class: arrangements
  intent: tower-red-green-yellow
  scene: a_blocks_04
  command: "Build a tower with the red cube as base, green next and yelow last."
  expect: ok
  goal:
    - {stacked: [red_cube, green_cube, yellow_cube]}
  ordered: false
  note: "the blue cube stays where it is"
- id: a-arr-0022
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Make a vertical row below the red cube: the blue cube 7 cm under it and the yellow cube 7 cm under the blue one."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0023
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "line up blue and yellow below the red block, 7 cm apart"
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0024
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Could you put the blue cube 7 cm below the red cube and the yellow cube another 7 cm below that?"
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0025
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Form a column going down from the red cube: first blue, then yellow, spaced 7 centimetres."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0026
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Put the blue block seven centimetres beneath the red block in the picture, and the yellow block 14 cm beneath the red one."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0027
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Please arrange red, blue, yellow in a line down the image, 7 cm between each, leaving the red cube where it is."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0028
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Blue goes 7cm below red, yellow goes 14cm below red."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0029
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Line the blue and the yellow cube up under the red cube, seventy millimetres apart."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0030
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Build a vertical line starting at the red cube and going down: blue, then yellow, 7 cm spacing."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0031
  class: arrangements
  intent: vertical-row-below-red
  scene: a_blocks_04
  command: "Place the blue cube 0.07 m below the red cube and the yellow cube 0.14 m below it."
  expect: ok
  goal:
    - {at_offset: {object: blue_cube, from: red_cube, direction: down, distance_m: 0.07}}
    - {at_offset: {object: yellow_cube, from: red_cube, direction: down, distance_m: 0.14}}
  ordered: false
  note: "below = image-down = world -x; distances measured from the red cube, which stays"
- id: a-arr-0032
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Put one cube in each corner: the biggest top-left, then clockwise from biggest to smallest."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0033
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "one block per corner, largest in the top left, going clockwise by size"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0034
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Could you put the red cube in the top left corner, the blue one top right, the green one bottom right and the yellow one bottom left?"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0035
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Place a cube in every corner of the table, clockwise from the upper left, in decreasing size."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0036
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Corners: red top-left, blue top-right, green bottom-right, yellow bottom-left."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0037
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Please spread the four cubes over the four corners, biggest at the top left and the rest clockwise, each smaller than the last."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0038
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Put the largest cube in the top left corner, the second largest in the top right, the third in the bottom right and the smallest in the bottom left."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0039
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Each corner gets one block: start top left with the biggest and go clockwise to the smallest."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0040
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Move the cubes to the four corners: red upper left, blue upper right, green lower right, yellow lower left."
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0041
  class: arrangements
  intent: one-per-corner-by-size
  scene: a_blocks_04
  command: "Distribute the cubes one per corner, clockwise from top-left, large to small"
  expect: ok
  goal:
    - {at_location: {object: red_cube, location: top_left}}
    - {at_location: {object: blue_cube, location: top_right}}
    - {at_location: {object: green_cube, location: bottom_right}}
    - {at_location: {object: yellow_cube, location: bottom_left}}
  ordered: false
  note: "sizes red > blue > green > yellow; clockwise from top-left: top_left, top_right, bottom_right, bottom_left"
- id: a-arr-0042
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Make a horizontal row with the orange cylinder in the middle: the green cube 6 cm to its left and the yellow cube 6 cm to its right."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0043
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "green block 6 cm left of the cylinder, yellow block 6 cm right of it, in a row"
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0044
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Could you line up the green cube, the orange cylinder and the yellow cube from left to right, 6 cm apart, keeping the cylinder where it is?"
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0045
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Put the green cube six centimetres left of the orange cylinder and the yellow cube six centimetres to the right of it."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0046
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Arrange a left-to-right row: green, cylinder, yellow, with 6 cm spacing around the cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0047
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Please place the green and yellow cubes either side of the orange cylinder, 60 mm away, green on the left."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0048
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Row across the picture: green cube, orange cylinder, yellow cube; 6cm between neighbours; don't move the cylinder."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0049
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Flank the orange cylinder with the green cube on the left and the yellow cube on the right, six cm each."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0050
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Set the green block 6 cm to the left of the orange cylinder and the yelow block 6 cm to its right."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
- id: a-arr-0051
  class: arrangements
  intent: horizontal-row-around-cylinder
  scene: a_blocks_04
  command: "Put the green cube 0.06 m left and the yellow cube 0.06 m right of the orange cylinder so the three make a horizontal line."
  expect: ok
  goal:
    - {at_offset: {object: green_cube, from: orange_cylinder, direction: left, distance_m: 0.06}}
    - {at_offset: {object: yellow_cube, from: orange_cylinder, direction: right, distance_m: 0.06}}
  ordered: false
  note: "left = image-left = world +y; offsets from the cylinder, which stays"
