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
set xrange [0:80]
set yrange [-0.6:7.6]
set title 'scene1: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '56.1 fps' at first 61.267, first 7 offset 0.8,0 left front font ',9'
set label '50.1 fps' at first 64.7756, first 6 offset 0.8,0 left front font ',9'
set label '49.1 fps' at first 54.4369, first 5 offset 0.8,0 left front font ',9'
set label '39.6 fps' at first 42.6248, first 4 offset 0.8,0 left front font ',9'
set label '33.9 fps' at first 36.9106, first 3 offset 0.8,0 left front font ',9'
set label '37.5 fps' at first 43.1321, first 2 offset 0.8,0 left front font ',9'
set label '39.1 fps' at first 44.1188, first 1 offset 0.8,0 left front font ',9'
set label '21.3 fps' at first 21.8188, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
56.1062 7 53.611 61.267
50.1409 6 31.5016 64.7756
49.0796 5 43.6156 54.4369
39.5637 4 36.0827 42.6248
33.8588 3 29.2143 36.9106
37.5189 2 34.0876 43.1321
39.0664 1 31.409 44.1188
e
56.1062 7 53.611 61.267
50.1409 6 31.5016 64.7756
49.0796 5 43.6156 54.4369
39.5637 4 36.0827 42.6248
33.8588 3 29.2143 36.9106
37.5189 2 34.0876 43.1321
39.0664 1 31.409 44.1188
e
21.2782 0 17.2814 21.8188
e
21.2782 0 17.2814 21.8188
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.921875
set bmargin at screen 0.773777
unset logscale x
unset logscale y
set xrange [0:417.677]
set yrange [-1.4:3.6]
set title 'scene1: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 100
set label '85.3 Mrays/s' at first 108.407, first 3 offset 0.8,0 left front font ',9'
set label '179.0 Mrays/s' at first 208.322, first 2 offset 0.8,0 left front font ',9'
set label '27.9 Mrays/s' at first 33.8398, first 1 offset 0.8,0 left front font ',9'
set label '36.3 Mrays/s' at first 45.645, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
85.2699 3 58.781 108.407
179.021 2 113.632 208.322
e
85.2699 3 58.781 108.407
179.021 2 113.632 208.322
e
27.8547 1 26.4717 33.8398
36.3084 0 27.3703 45.645
e
27.8547 1 26.4717 33.8398
36.3084 0 27.3703 45.645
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
1 75.0922 70.6344 77.4377
2 73.3156 59.4456 75.4136
4 57.8203 45.5635 60.5602
8 40.7974 36.1351 43.1174
e
1 55.4074 45.9415 57.4742
2 48.613 41.0887 49.7906
4 41.0511 34.9427 41.8279
8 32.6078 27.9153 33.2326
e
1 44.0778 37.7344 55.9006
2 47.3878 40.2932 49.1734
4 39.6771 33.7481 41.7643
8 26.0565 21.4313 31.7697
e
1 82.5595 68.6922 86.5936
2 73.8965 60.9388 76.5615
4 57.7515 47.9391 59.0845
8 34.5254 27.5353 35.2083
e
1 45.7483 37.9429 47.2601
2 33.8352 27.0725 34.6709
4 19.5228 19.226 21.0755
8 9.69306 9.65428 9.80556
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:15]
set yrange [-0.6:7.6]
set title 'scene2: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 5
set label '9.42 fps' at first 9.58157, first 7 offset 0.8,0 left front font ',9'
set label '9.06 fps' at first 10.2285, first 6 offset 0.8,0 left front font ',9'
set label '9.57 fps' at first 11.8002, first 5 offset 0.8,0 left front font ',9'
set label '8.83 fps' at first 8.98335, first 4 offset 0.8,0 left front font ',9'
set label '8.87 fps' at first 11.1213, first 3 offset 0.8,0 left front font ',9'
set label '7.80 fps' at first 8.89759, first 2 offset 0.8,0 left front font ',9'
set label '10.7 fps' at first 11.5894, first 1 offset 0.8,0 left front font ',9'
set label '1.39 fps' at first 1.51419, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
9.42421 7 9.31584 9.58157
9.05591 6 8.88573 10.2285
9.57205 5 9.39443 11.8002
8.82911 4 8.53191 8.98335
8.87451 3 8.45223 11.1213
7.79758 2 7.48559 8.89759
10.7139 1 9.04061 11.5894
e
9.42421 7 9.31584 9.58157
9.05591 6 8.88573 10.2285
9.57205 5 9.39443 11.8002
8.82911 4 8.53191 8.98335
8.87451 3 8.45223 11.1213
7.79758 2 7.48559 8.89759
10.7139 1 9.04061 11.5894
e
1.39068 0 1.33521 1.51419
e
1.39068 0 1.33521 1.51419
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:587.342]
set yrange [-1.4:3.6]
set title 'scene2: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '106.1 Mrays/s' at first 135.184, first 3 offset 0.8,0 left front font ',9'
set label '225.1 Mrays/s' at first 292.944, first 2 offset 0.8,0 left front font ',9'
set label '30.2 Mrays/s' at first 31.1305, first 1 offset 0.8,0 left front font ',9'
set label '18.7 Mrays/s' at first 18.9816, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
106.082 3 79.7618 135.184
225.112 2 138.235 292.944
e
106.082 3 79.7618 135.184
225.112 2 138.235 292.944
e
30.1812 1 29.1682 31.1305
18.6836 0 18.5037 18.9816
e
30.1812 1 29.1682 31.1305
18.6836 0 18.5037 18.9816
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
1 13.2612 12.8422 13.6858
2 11.8119 11.5412 11.9428
4 13.1641 11.1534 13.2678
8 9.88188 9.5439 10.0743
e
1 12.0007 11.7421 12.5153
2 10.5662 10.3026 10.7565
4 7.10865 7.03077 7.23798
8 9.34795 8.16207 9.45743
e
1 12.3107 11.8176 12.5312
2 10.6083 10.4958 12.7171
4 7.064 7.03418 7.25268
8 9.36198 8.43683 9.40937
e
1 13.4808 11.9568 13.7432
2 16.0539 14.997 16.4473
4 12.0215 8.98771 12.7598
8 9.98692 9.93197 10.0919
e
1 5.94148 5.90838 5.99822
2 5.43956 5.42617 5.5816
4 3.47674 3.2943 3.5216
8 1.92487 1.79968 1.95887
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:91.2448]
set yrange [-0.6:7.6]
set title 'scene3: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '38.1 fps' at first 43.497, first 7 offset 0.8,0 left front font ',9'
set label '35.8 fps' at first 44.4415, first 6 offset 0.8,0 left front font ',9'
set label '38.1 fps' at first 46.3371, first 5 offset 0.8,0 left front font ',9'
set label '30.4 fps' at first 36.0216, first 4 offset 0.8,0 left front font ',9'
set label '31.0 fps' at first 38.4981, first 3 offset 0.8,0 left front font ',9'
set label '68.0 fps' at first 74.1735, first 2 offset 0.8,0 left front font ',9'
set label '53.6 fps' at first 59.2414, first 1 offset 0.8,0 left front font ',9'
set label '10.7 fps' at first 10.7195, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
38.0706 7 31.858 43.497
35.7684 6 27.7169 44.4415
38.0697 5 34.1874 46.3371
30.4196 4 26.2838 36.0216
31.0175 3 27.3872 38.4981
67.9589 2 51.6884 74.1735
53.629 1 41.8841 59.2414
e
38.0706 7 31.858 43.497
35.7684 6 27.7169 44.4415
38.0697 5 34.1874 46.3371
30.4196 4 26.2838 36.0216
31.0175 3 27.3872 38.4981
67.9589 2 51.6884 74.1735
53.629 1 41.8841 59.2414
e
10.6661 0 10.0735 10.7195
e
10.6661 0 10.0735 10.7195
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:689.404]
set yrange [-1.4:3.6]
set title 'scene3: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '118.6 Mrays/s' at first 130.275, first 3 offset 0.8,0 left front font ',9'
set label '285.6 Mrays/s' at first 343.848, first 2 offset 0.8,0 left front font ',9'
set label '27.8 Mrays/s' at first 28.4573, first 1 offset 0.8,0 left front font ',9'
set label '28.3 Mrays/s' at first 28.79, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
118.573 3 83.9895 130.275
285.63 2 198.656 343.848
e
118.573 3 83.9895 130.275
285.63 2 198.656 343.848
e
27.8127 1 25.2634 28.4573
28.3139 0 19.995 28.79
e
27.8127 1 25.2634 28.4573
28.3139 0 19.995 28.79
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
1 53.3848 44.6554 56.7221
2 47.8558 36.017 50.3997
4 40.7689 29.4834 41.7688
8 34.6041 28.0853 35.4972
e
1 42.7813 33.6771 43.5153
2 29.7188 28.3538 30.8577
4 27.0376 26.4641 32.4149
8 27.5684 22.6511 29.7462
e
1 41.719 34.5614 44.0915
2 29.4261 28.7622 30.6865
4 32.8889 31.8535 34.1747
8 29.8693 22.7827 30.3802
e
1 54.2023 41.0615 55.9259
2 35.1397 28.0505 40.2873
4 38.3887 35.83 40.6628
8 34.1181 26.0543 35.6846
e
1 29.3528 22.3556 30.858
2 16.7683 15.4222 20.9051
4 16.5276 13.2003 16.9834
8 11.6915 9.65568 11.8381
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:87.4763]
set yrange [-0.6:7.6]
set title 'spheres1000: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '68.6 fps' at first 71.1101, first 7 offset 0.8,0 left front font ',9'
set label '59.3 fps' at first 60.2696, first 6 offset 0.8,0 left front font ',9'
set label '58.4 fps' at first 59.7286, first 5 offset 0.8,0 left front font ',9'
set label '45.0 fps' at first 47.5749, first 4 offset 0.8,0 left front font ',9'
set label '30.2 fps' at first 33.4024, first 3 offset 0.8,0 left front font ',9'
set label '37.4 fps' at first 39.2463, first 2 offset 0.8,0 left front font ',9'
set label '35.4 fps' at first 37.2587, first 1 offset 0.8,0 left front font ',9'
set label '22.0 fps' at first 22.2781, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
68.6417 7 59.2021 71.1101
59.2761 6 55.139 60.2696
58.3527 5 48.2632 59.7286
45.0454 4 35.1222 47.5749
30.2082 3 21.4769 33.4024
37.3691 2 26.7001 39.2463
35.3527 1 30.2426 37.2587
e
68.6417 7 59.2021 71.1101
59.2761 6 55.139 60.2696
58.3527 5 48.2632 59.7286
45.0454 4 35.1222 47.5749
30.2082 3 21.4769 33.4024
37.3691 2 26.7001 39.2463
35.3527 1 30.2426 37.2587
e
21.9793 0 20.7944 22.2781
e
21.9793 0 20.7944 22.2781
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:164.996]
set yrange [-1.4:3.6]
set title 'spheres1000: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 50
set label '69.8 Mrays/s' at first 70.9411, first 3 offset 0.8,0 left front font ',9'
set label '85.5 Mrays/s' at first 87.8092, first 2 offset 0.8,0 left front font ',9'
set label '19.6 Mrays/s' at first 19.7115, first 1 offset 0.8,0 left front font ',9'
set label '24.8 Mrays/s' at first 31.6342, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
69.7804 3 62.6565 70.9411
85.5438 2 74.3179 87.8092
e
69.7804 3 62.6565 70.9411
85.5438 2 74.3179 87.8092
e
19.6304 1 18.8826 19.7115
24.7696 0 22.2107 31.6342
e
19.6304 1 18.8826 19.7115
24.7696 0 22.2107 31.6342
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
1 74.5616 70.9587 76.7277
2 51.0154 43.4007 54.0143
4 36.9644 35.016 38.4026
8 23.1203 19.7467 24.3145
e
1 39.6235 37.9853 41.5624
2 33.3794 30.9085 34.1919
4 25.9082 17.9172 26.7823
8 18.0337 15.6753 18.9285
e
1 41.2484 38.5202 41.5269
2 33.2424 30.6308 34.2561
4 25.2024 21.8786 26.3349
8 18.1811 14.6447 18.6551
e
1 73.8466 61.3147 77.2457
2 53.8665 51.5405 55.826
4 36.5138 31.5891 37.399
8 22.584 21.7666 23.7915
e
1 44.0306 36.5234 45.7494
2 30.2587 29.3124 31.2306
4 17.3292 15.4019 17.9921
8 9.39928 9.11029 9.65093
e
unset multiplot
