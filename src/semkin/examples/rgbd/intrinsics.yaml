width: 640
height: 480
fx: 625.2213755265124
fy: 625.2213755265124
cx: 319.5
cy: 239.5
pixel_centers: integer
