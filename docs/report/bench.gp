# paprsek bench's plot, written by paprsek from the bench's rows
set terminal pngcairo size 1560,1472 font 'Sans,9' noenhanced background rgb 'white'
set output 'docs/report/bench.png'
set multiplot title "paprsek bench at 640x480 (medians; error bars: the fastest and the slowest frame)\nAMD EPYC, 2 threads, avx2 (8 float lanes), GL: llvmpipe (LLVM 15.0.6, 256 bits), peer: Embree 3.13.5" font ',12'
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.921875
set bmargin at screen 0.773777
unset logscale x
unset logscale y
set xrange [0:89.0899]
set yrange [-0.6:7.6]
set title 'scene1: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '69.0 fps' at first 72.4218, first 7 offset 0.8,0 left front font ',9'
set label '28.6 fps' at first 34.4252, first 6 offset 0.8,0 left front font ',9'
set label '29.8 fps' at first 35.6091, first 5 offset 0.8,0 left front font ',9'
set label '52.8 fps' at first 64.3675, first 4 offset 0.8,0 left front font ',9'
set label '53.4 fps' at first 56.9496, first 3 offset 0.8,0 left front font ',9'
set label '47.7 fps' at first 52.778, first 2 offset 0.8,0 left front font ',9'
set label '50.7 fps' at first 64.1318, first 1 offset 0.8,0 left front font ',9'
set label '24.5 fps' at first 25.8759, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
68.9751 7 56.6524 72.4218
28.6173 6 26.7997 34.4252
29.7586 5 27.8721 35.6091
52.7587 4 44.9129 64.3675
53.391 3 47.1821 56.9496
47.6522 2 39.6855 52.778
50.6753 1 39.7436 64.1318
e
68.9751 7 56.6524 72.4218
28.6173 6 26.7997 34.4252
29.7586 5 27.8721 35.6091
52.7587 4 44.9129 64.3675
53.391 3 47.1821 56.9496
47.6522 2 39.6855 52.778
50.6753 1 39.7436 64.1318
e
24.5211 0 22.0788 25.8759
e
24.5211 0 22.0788 25.8759
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.921875
set bmargin at screen 0.773777
unset logscale x
unset logscale y
set xrange [0:473.554]
set yrange [-1.4:3.6]
set title 'scene1: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 100
set label '116.9 Mrays/s' at first 126.177, first 3 offset 0.8,0 left front font ',9'
set label '215.6 Mrays/s' at first 236.191, first 2 offset 0.8,0 left front font ',9'
set label '28.8 Mrays/s' at first 32.1593, first 1 offset 0.8,0 left front font ',9'
set label '41.9 Mrays/s' at first 45.7059, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
116.921 3 89.922 126.177
215.559 2 137.634 236.191
e
116.921 3 89.922 126.177
215.559 2 137.634 236.191
e
28.8316 1 24.535 32.1593
41.9105 0 30.5999 45.7059
e
28.8316 1 24.535 32.1593
41.9105 0 30.5999 45.7059
e
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.727564
set rmargin at screen 0.855769
set tmargin at screen 0.921875
set bmargin at screen 0.773777
set logscale x
unset logscale y
set xrange [0.8:10]
set yrange [0:100]
set logscale x 2
set xtics (1, 2, 4, 8)
set title 'scene1: the optimisations (graph 4.2)' font ',11'
set xlabel 'lights'
set ylabel 'frames per second'
set key at screen 0.865385,0.921875 left top Left reverse samplen 2 font ',9'
plot '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'trace (all on)', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'trace --no-precompute', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'trace --no-camera-space', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#8e44ad' title 'trace --no-shadow-cache', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#7f7f7f' title 'trace --no-shadow-packets'
1 94.3273 81.7374 98.8045
2 79.8517 60.6053 83.0855
4 62.7015 56.5851 65.4712
8 41.2371 34.0682 43.63
e
1 54.6334 36.1479 56.8282
2 50.9778 45.3174 52.7855
4 44.1217 41.4554 45.1775
8 33.2449 31.9345 34.3684
e
1 52.5437 41.7727 57.0216
2 50.5249 43.9845 52.5467
4 41.559 36.6067 44.7774
8 33.4044 30.0001 34.3777
e
1 90.8998 67.1578 97.7574
2 82.066 73.9104 84.0569
4 60.4597 47.9382 64.1853
8 43.3214 41.642 45.5394
e
1 47.6159 39.5382 51.8057
2 35.3662 34.1537 36.5408
4 17.5328 16.8335 17.8573
8 11.7453 10.089 12.1427
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:17.7369]
set yrange [-0.6:7.6]
set title 'scene2: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 5
set label '12.0 fps' at first 12.2291, first 7 offset 0.8,0 left front font ',9'
set label '2.74 fps' at first 2.75368, first 6 offset 0.8,0 left front font ',9'
set label '2.79 fps' at first 2.81455, first 5 offset 0.8,0 left front font ',9'
set label '11.0 fps' at first 11.271, first 4 offset 0.8,0 left front font ',9'
set label '11.3 fps' at first 11.6869, first 3 offset 0.8,0 left front font ',9'
set label '13.1 fps' at first 13.6151, first 2 offset 0.8,0 left front font ',9'
set label '13.8 fps' at first 14.4185, first 1 offset 0.8,0 left front font ',9'
set label '1.74 fps' at first 1.74658, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
11.9896 7 11.6956 12.2291
2.73523 6 2.70813 2.75368
2.78986 5 2.71321 2.81455
11.049 4 10.6305 11.271
11.292 3 9.24419 11.6869
13.1219 2 11.9881 13.6151
13.7926 1 10.2727 14.4185
e
11.9896 7 11.6956 12.2291
2.73523 6 2.70813 2.75368
2.78986 5 2.71321 2.81455
11.049 4 10.6305 11.271
11.292 3 9.24419 11.6869
13.1219 2 11.9881 13.6151
13.7926 1 10.2727 14.4185
e
1.74336 0 1.72724 1.74658
e
1.74336 0 1.72724 1.74658
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:715.72]
set yrange [-1.4:3.6]
set title 'scene2: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '134.4 Mrays/s' at first 143.17, first 3 offset 0.8,0 left front font ',9'
set label '329.4 Mrays/s' at first 356.974, first 2 offset 0.8,0 left front font ',9'
set label '30.5 Mrays/s' at first 31.3438, first 1 offset 0.8,0 left front font ',9'
set label '24.3 Mrays/s' at first 25.8697, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
134.392 3 66.0904 143.17
329.408 2 244.332 356.974
e
134.392 3 66.0904 143.17
329.408 2 244.332 356.974
e
30.5303 1 27.8721 31.3438
24.2696 0 22.0763 25.8697
e
30.5303 1 27.8721 31.3438
24.2696 0 22.0763 25.8697
e
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.727564
set rmargin at screen 0.855769
set tmargin at screen 0.685462
set bmargin at screen 0.537364
set logscale x
unset logscale y
set xrange [0.8:10]
set yrange [0:20]
set logscale x 2
set xtics (1, 2, 4, 8)
set title 'scene2: the optimisations (graph 4.2)' font ',11'
set xlabel 'lights'
set ylabel 'frames per second'
set key at screen 0.865385,0.685462 left top Left reverse samplen 2 font ',9'
plot '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'trace (all on)', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'trace --no-precompute', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'trace --no-camera-space', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#8e44ad' title 'trace --no-shadow-cache', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#7f7f7f' title 'trace --no-shadow-packets'
1 18.5049 16.165 18.7795
2 15.8337 15.3505 16.7926
4 11.6536 10.9634 12.9623
8 9.54468 9.09678 9.61474
e
1 15.3399 13.237 16.1609
2 13.9023 12.3218 14.5278
4 11.6897 11.0142 12.0215
8 8.81094 8.60556 8.97521
e
1 15.6231 13.161 16.653
2 14.2568 11.3231 14.8195
4 11.9851 11.438 12.2726
8 9.35106 9.1493 9.62677
e
1 17.6736 16.5229 18.5046
2 15.8511 13.721 16.4223
4 13.092 12.9447 13.2557
8 9.70283 9.57965 9.90864
e
1 7.75904 7.50677 7.97919
2 5.71372 5.65592 5.75377
4 3.46327 3.43576 3.47281
8 1.97852 1.92149 2.04394
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:83.4732]
set yrange [-0.6:7.6]
set title 'scene3: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '45.7 fps' at first 46.9561, first 7 offset 0.8,0 left front font ',9'
set label '17.6 fps' at first 17.7776, first 6 offset 0.8,0 left front font ',9'
set label '17.5 fps' at first 17.6869, first 5 offset 0.8,0 left front font ',9'
set label '36.5 fps' at first 37.292, first 4 offset 0.8,0 left front font ',9'
set label '33.6 fps' at first 35.5644, first 3 offset 0.8,0 left front font ',9'
set label '61.9 fps' at first 67.856, first 2 offset 0.8,0 left front font ',9'
set label '59.3 fps' at first 62.2812, first 1 offset 0.8,0 left front font ',9'
set label '10.3 fps' at first 10.4961, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
45.6643 7 42.4701 46.9561
17.5733 6 16.7356 17.7776
17.4616 5 14.4497 17.6869
36.5452 4 34.4948 37.292
33.5926 3 27.557 35.5644
61.9085 2 56.9139 67.856
59.29 1 53.6265 62.2812
e
45.6643 7 42.4701 46.9561
17.5733 6 16.7356 17.7776
17.4616 5 14.4497 17.6869
36.5452 4 34.4948 37.292
33.5926 3 27.557 35.5644
61.9085 2 56.9139 67.856
59.29 1 53.6265 62.2812
e
10.3077 0 9.22228 10.4961
e
10.3077 0 9.22228 10.4961
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:593.009]
set yrange [-1.4:3.6]
set title 'scene3: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '130.3 Mrays/s' at first 133.932, first 3 offset 0.8,0 left front font ',9'
set label '266.2 Mrays/s' at first 295.77, first 2 offset 0.8,0 left front font ',9'
set label '24.8 Mrays/s' at first 25.3749, first 1 offset 0.8,0 left front font ',9'
set label '29.6 Mrays/s' at first 30.786, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
130.32 3 105.282 133.932
266.242 2 196.06 295.77
e
130.32 3 105.282 133.932
266.242 2 196.06 295.77
e
24.7913 1 21.5251 25.3749
29.6209 0 27.6554 30.786
e
24.7913 1 21.5251 25.3749
29.6209 0 27.6554 30.786
e
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.727564
set rmargin at screen 0.855769
set tmargin at screen 0.449049
set bmargin at screen 0.300951
set logscale x
unset logscale y
set xrange [0.8:10]
set yrange [0:60]
set logscale x 2
set xtics (1, 2, 4, 8)
set title 'scene3: the optimisations (graph 4.2)' font ',11'
set xlabel 'lights'
set ylabel 'frames per second'
set key at screen 0.865385,0.449049 left top Left reverse samplen 2 font ',9'
plot '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'trace (all on)', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'trace --no-precompute', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'trace --no-camera-space', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#8e44ad' title 'trace --no-shadow-cache', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#7f7f7f' title 'trace --no-shadow-packets'
1 51.0251 48.4435 52.7858
2 46.7177 43.4934 47.5581
4 41.229 39.2517 42.012
8 35.0743 32.4241 35.4739
e
1 40.8042 39.8149 41.5747
2 38.2124 36.7177 38.8166
4 34.3509 31.0813 34.7339
8 29.9023 28.8043 30.2514
e
1 41.6475 32.5663 42.3713
2 38.4553 33.0809 39.0964
4 34.267 30.1936 34.7507
8 30.1517 27.755 30.5211
e
1 51.6639 41.827 53.2136
2 45.9103 44.0263 47.1222
4 40.5168 35.486 41.6755
8 34.5773 30.0806 35.5957
e
1 28.4777 27.0047 29.2071
2 21.8588 21.2632 22.1136
4 16.5052 14.5221 16.9835
8 11.6361 9.62881 11.7009
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:86.5744]
set yrange [-0.6:7.6]
set title 'spheres1000: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '68.3 fps' at first 70.3769, first 7 offset 0.8,0 left front font ',9'
set label '29.2 fps' at first 29.8918, first 6 offset 0.8,0 left front font ',9'
set label '28.9 fps' at first 34.3905, first 5 offset 0.8,0 left front font ',9'
set label '50.7 fps' at first 53.9409, first 4 offset 0.8,0 left front font ',9'
set label '36.3 fps' at first 38.4753, first 3 offset 0.8,0 left front font ',9'
set label '39.1 fps' at first 40.8168, first 2 offset 0.8,0 left front font ',9'
set label '35.5 fps' at first 36.9163, first 1 offset 0.8,0 left front font ',9'
set label '21.4 fps' at first 21.9684, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
68.3091 7 61.6477 70.3769
29.202 6 27.4808 29.8918
28.9118 5 25.9783 34.3905
50.7152 4 41.8932 53.9409
36.2518 3 30.0735 38.4753
39.083 2 34.3514 40.8168
35.5262 1 33.9871 36.9163
e
68.3091 7 61.6477 70.3769
29.202 6 27.4808 29.8918
28.9118 5 25.9783 34.3905
50.7152 4 41.8932 53.9409
36.2518 3 30.0735 38.4753
39.083 2 34.3514 40.8168
35.5262 1 33.9871 36.9163
e
21.4261 0 19.5798 21.9684
e
21.4261 0 19.5798 21.9684
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:163.749]
set yrange [-1.4:3.6]
set title 'spheres1000: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 50
set label '68.0 Mrays/s' at first 69.685, first 3 offset 0.8,0 left front font ',9'
set label '79.7 Mrays/s' at first 87.1455, first 2 offset 0.8,0 left front font ',9'
set label '18.4 Mrays/s' at first 19.3246, first 1 offset 0.8,0 left front font ',9'
set label '28.6 Mrays/s' at first 29.6005, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
68.0437 3 56.9791 69.685
79.6895 2 63.2136 87.1455
e
68.0437 3 56.9791 69.685
79.6895 2 63.2136 87.1455
e
18.3516 1 15.8737 19.3246
28.582 0 24.5967 29.6005
e
18.3516 1 15.8737 19.3246
28.582 0 24.5967 29.6005
e
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.727564
set rmargin at screen 0.855769
set tmargin at screen 0.212636
set bmargin at screen 0.064538
set logscale x
unset logscale y
set xrange [0.8:10]
set yrange [0:80]
set logscale x 2
set xtics (1, 2, 4, 8)
set title 'spheres1000: the optimisations (graph 4.2)' font ',11'
set xlabel 'lights'
set ylabel 'frames per second'
set key at screen 0.865385,0.212636 left top Left reverse samplen 2 font ',9'
plot '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'trace (all on)', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'trace --no-precompute', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'trace --no-camera-space', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#8e44ad' title 'trace --no-shadow-cache', '-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '#7f7f7f' title 'trace --no-shadow-packets'
1 75.2621 60.8639 77.7309
2 51.2447 32.6465 55.8338
4 36.1229 31.4117 37.4275
8 18.5502 16.3045 19.1858
e
1 38.221 34.3415 40.4475
2 31.0591 25.6922 32.7693
4 24.6283 21.7034 26.2015
8 14.4109 13.7219 14.8347
e
1 36.383 26.5085 38.392
2 30.3411 26.3785 33.2267
4 23.2985 19.7818 25.0777
8 14.695 14.2668 17.4388
e
1 50.6781 42.1487 63.9223
2 51.2355 42.3286 54.1518
4 29.3767 24.6879 31.7533
8 22.3602 20.4553 23.2077
e
1 36.6734 34.2417 42.4254
2 28.6967 23.6478 30.0933
4 14.7419 13.4704 17.2026
8 9.89749 9.39611 10.161
e
unset multiplot
