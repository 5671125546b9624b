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
set xrange [0:103.188]
set yrange [-0.6:7.6]
set title 'scene1: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 50
set label '60.6 fps' at first 83.8821, first 7 offset 0.8,0 left front font ',9'
set label '51.6 fps' at first 66.7922, first 6 offset 0.8,0 left front font ',9'
set label '59.0 fps' at first 75.2321, first 5 offset 0.8,0 left front font ',9'
set label '61.8 fps' at first 65.3821, first 4 offset 0.8,0 left front font ',9'
set label '51.5 fps' at first 54.6983, first 3 offset 0.8,0 left front font ',9'
set label '48.7 fps' at first 52.2772, first 2 offset 0.8,0 left front font ',9'
set label '49.1 fps' at first 51.2526, first 1 offset 0.8,0 left front font ',9'
set label '23.7 fps' at first 25.6433, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
60.5876 7 40.6426 83.8821
51.5679 6 36.8334 66.7922
59.0302 5 43.5793 75.2321
61.8114 4 45.7287 65.3821
51.5399 3 40.6532 54.6983
48.7371 2 36.4413 52.2772
49.0899 1 39.2235 51.2526
e
60.5876 7 40.6426 83.8821
51.5679 6 36.8334 66.7922
59.0302 5 43.5793 75.2321
61.8114 4 45.7287 65.3821
51.5399 3 40.6532 54.6983
48.7371 2 36.4413 52.2772
49.0899 1 39.2235 51.2526
e
23.7336 0 19.6481 25.6433
e
23.7336 0 19.6481 25.6433
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.921875
set bmargin at screen 0.773777
unset logscale x
unset logscale y
set xrange [0:460.743]
set yrange [-1.4:3.6]
set title 'scene1: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 100
set label '96.6 Mrays/s' at first 121.152, first 3 offset 0.8,0 left front font ',9'
set label '210.6 Mrays/s' at first 229.801, first 2 offset 0.8,0 left front font ',9'
set label '29.3 Mrays/s' at first 31.0022, first 1 offset 0.8,0 left front font ',9'
set label '40.4 Mrays/s' at first 43.7568, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
96.6199 3 42.7897 121.152
210.633 2 147.507 229.801
e
96.6199 3 42.7897 121.152
210.633 2 147.507 229.801
e
29.32 1 24.1312 31.0022
40.4219 0 27.3948 43.7568
e
29.32 1 24.1312 31.0022
40.4219 0 27.3948 43.7568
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
1 87.567 53.0653 94.3432
2 80.6754 51.6801 84.6819
4 57.3524 44.2744 59.8
8 43.7945 36.3795 45.6602
e
1 55.5895 47.3518 58.4546
2 51.3019 35.4891 53.3891
4 39.9182 33.5748 42.8984
8 31.8348 27.8519 32.9839
e
1 54.0408 51.291 57.0978
2 49.52 35.754 50.8006
4 41.4757 39.0514 43.4567
8 31.6307 29.8361 32.9098
e
1 89.2352 45.0489 93.5699
2 40.0539 37.5177 81.9242
4 58.3796 51.8796 62.1976
8 41.5837 33.5838 43.0801
e
1 46.5142 34.7109 51.0376
2 32.3093 25.4726 33.6043
4 20.9584 20.1236 22.1499
8 11.4185 9.68345 12.1746
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:17.1542]
set yrange [-0.6:7.6]
set title 'scene2: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 5
set label '11.8 fps' at first 12.3386, first 7 offset 0.8,0 left front font ',9'
set label '11.0 fps' at first 12.0778, first 6 offset 0.8,0 left front font ',9'
set label '11.5 fps' at first 12.135, first 5 offset 0.8,0 left front font ',9'
set label '9.17 fps' at first 11.5462, first 4 offset 0.8,0 left front font ',9'
set label '8.69 fps' at first 11.1829, first 3 offset 0.8,0 left front font ',9'
set label '10.7 fps' at first 13.1785, first 2 offset 0.8,0 left front font ',9'
set label '13.2 fps' at first 13.9447, first 1 offset 0.8,0 left front font ',9'
set label '1.58 fps' at first 1.57884, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
11.8375 7 9.63076 12.3386
11.0337 6 10.2115 12.0778
11.5052 5 9.30873 12.135
9.17414 4 8.51346 11.5462
8.68941 3 6.62068 11.1829
10.6934 2 9.72252 13.1785
13.2229 1 11.5688 13.9447
e
11.8375 7 9.63076 12.3386
11.0337 6 10.2115 12.0778
11.5052 5 9.30873 12.135
9.17414 4 8.51346 11.5462
8.68941 3 6.62068 11.1829
10.6934 2 9.72252 13.1785
13.2229 1 11.5688 13.9447
e
1.57507 0 1.5037 1.57884
e
1.57507 0 1.5037 1.57884
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.685462
set bmargin at screen 0.537364
unset logscale x
unset logscale y
set xrange [0:611.091]
set yrange [-1.4:3.6]
set title 'scene2: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '129.7 Mrays/s' at first 136.45, first 3 offset 0.8,0 left front font ',9'
set label '282.1 Mrays/s' at first 304.789, first 2 offset 0.8,0 left front font ',9'
set label '28.3 Mrays/s' at first 30.5054, first 1 offset 0.8,0 left front font ',9'
set label '22.6 Mrays/s' at first 24.7321, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
129.746 3 74.6291 136.45
282.082 2 251.653 304.789
e
129.746 3 74.6291 136.45
282.082 2 251.653 304.789
e
28.3354 1 25.3778 30.5054
22.6308 0 19.5363 24.7321
e
28.3354 1 25.3778 30.5054
22.6308 0 19.5363 24.7321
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
1 13.9903 12.6681 16.7886
2 14.9338 11.5389 15.9988
4 7.48683 6.96976 10.1983
8 8.85082 8.70731 9.17322
e
1 10.9878 10.5547 11.86
2 11.2942 6.83055 13.1402
4 9.25778 7.95437 11.2883
8 8.71284 8.12057 9.25883
e
1 11.917 7.92682 13.486
2 12.7206 10.8285 13.9777
4 11.1255 9.54763 11.4564
8 8.87751 8.5792 9.09083
e
1 16.8648 14.3272 17.3745
2 10.1303 8.11688 11.7729
4 12.5226 11.8331 13.2093
8 8.54114 6.90384 9.36032
e
1 6.9904 6.81821 7.54706
2 3.05845 3.01604 3.12011
4 2.76424 2.56883 3.24753
8 1.87454 1.81032 1.91284
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:81.2497]
set yrange [-0.6:7.6]
set title 'scene3: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '42.9 fps' at first 46.2293, first 7 offset 0.8,0 left front font ',9'
set label '37.6 fps' at first 39.3732, first 6 offset 0.8,0 left front font ',9'
set label '40.8 fps' at first 43.8443, first 5 offset 0.8,0 left front font ',9'
set label '36.4 fps' at first 38.0958, first 4 offset 0.8,0 left front font ',9'
set label '26.7 fps' at first 35.3242, first 3 offset 0.8,0 left front font ',9'
set label '50.4 fps' at first 65.7566, first 2 offset 0.8,0 left front font ',9'
set label '53.7 fps' at first 66.0485, first 1 offset 0.8,0 left front font ',9'
set label '7.78 fps' at first 7.92374, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
42.8923 7 36.3531 46.2293
37.6116 6 34.4979 39.3732
40.7902 5 29.5742 43.8443
36.4451 4 22.0916 38.0958
26.7183 3 21.2695 35.3242
50.4017 2 45.6671 65.7566
53.7423 1 41.8228 66.0485
e
42.8923 7 36.3531 46.2293
37.6116 6 34.4979 39.3732
40.7902 5 29.5742 43.8443
36.4451 4 22.0916 38.0958
26.7183 3 21.2695 35.3242
50.4017 2 45.6671 65.7566
53.7423 1 41.8228 66.0485
e
7.78235 0 7.06314 7.92374
e
7.78235 0 7.06314 7.92374
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.449049
set bmargin at screen 0.300951
unset logscale x
unset logscale y
set xrange [0:625.624]
set yrange [-1.4:3.6]
set title 'scene3: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 200
set label '95.3 Mrays/s' at first 105.383, first 3 offset 0.8,0 left front font ',9'
set label '263.1 Mrays/s' at first 312.037, first 2 offset 0.8,0 left front font ',9'
set label '21.8 Mrays/s' at first 26.5473, first 1 offset 0.8,0 left front font ',9'
set label '28.0 Mrays/s' at first 29.1914, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
95.3243 3 35.7194 105.383
263.051 2 152.231 312.037
e
95.3243 3 35.7194 105.383
263.051 2 152.231 312.037
e
21.8075 1 18.9399 26.5473
27.9781 0 23.4155 29.1914
e
21.8075 1 18.9399 26.5473
27.9781 0 23.4155 29.1914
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
1 47.8958 38.4157 50.0809
2 42.7479 33.3187 46.0259
4 38.4077 30.3249 41.365
8 33.9507 28.2109 35.4745
e
1 37.0721 34.7464 40.7563
2 29.2056 27.4394 30.2713
4 31.6526 29.5967 33.5206
8 28.2238 25.8562 29.9067
e
1 38.2112 35.3456 40.8338
2 29.4979 26.5799 35.8798
4 31.7995 30.3713 33.072
8 28.0322 23.8875 30.3057
e
1 48.9018 36.619 51.3679
2 37.0312 35.0938 45.4955
4 39.7917 37.1168 41.5908
8 33.722 31.8105 35.302
e
1 27.0258 24.4032 28.4629
2 16.2751 15.7739 17.0125
4 16.4579 15.897 16.8731
8 11.4622 11.3053 11.7238
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.137821
set rmargin at screen 0.378205
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:84.6426]
set yrange [-0.6:7.6]
set title 'spheres1000: frames per second (blue paprsek, orange Embree)' font ',11'
set xlabel 'frames per second'
unset ylabel
unset key
set ytics ('trace' 7, 'id-raw' 6, 'id-fallback' 5, 'id-exact' 4, 'id-exact --tess auto' 3, 'subsample 20x15' 2, 'subsample 80x60' 1, 'embree' 0) scale 0
set xtics nomirror 0, 20
set label '66.5 fps' at first 68.8066, first 7 offset 0.8,0 left front font ',9'
set label '57.6 fps' at first 59.8824, first 6 offset 0.8,0 left front font ',9'
set label '57.5 fps' at first 59.6637, first 5 offset 0.8,0 left front font ',9'
set label '52.7 fps' at first 54.4268, first 4 offset 0.8,0 left front font ',9'
set label '27.9 fps' at first 37.4796, first 3 offset 0.8,0 left front font ',9'
set label '30.8 fps' at first 36.3106, first 2 offset 0.8,0 left front font ',9'
set label '27.5 fps' at first 33.2829, first 1 offset 0.8,0 left front font ',9'
set label '20.3 fps' at first 21.4417, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
66.5162 7 53.6991 68.8066
57.6037 6 49.9146 59.8824
57.4919 5 49.5508 59.6637
52.6677 4 28.9029 54.4268
27.8687 3 21.3032 37.4796
30.7772 2 25.5862 36.3106
27.4988 1 24.1876 33.2829
e
66.5162 7 53.6991 68.8066
57.6037 6 49.9146 59.8824
57.4919 5 49.5508 59.6637
52.6677 4 28.9029 54.4268
27.8687 3 21.3032 37.4796
30.7772 2 25.5862 36.3106
27.4988 1 24.1876 33.2829
e
20.3399 0 16.3139 21.4417
e
20.3399 0 16.3139 21.4417
e
reset
set grid x lc rgb '#dddddd'
set lmargin at screen 0.512821
set rmargin at screen 0.647436
set tmargin at screen 0.212636
set bmargin at screen 0.064538
unset logscale x
unset logscale y
set xrange [0:157.332]
set yrange [-1.4:3.6]
set title 'spheres1000: ray kernels alone' font ',11'
set xlabel 'million rays per second'
unset ylabel
unset key
set ytics ('primary rays' 3, 'shadow rays' 2, 'embree primary rays x16' 1, 'embree shadow rays x16' 0) scale 0
set xtics nomirror 0, 50
set label '64.4 Mrays/s' at first 69.2954, first 3 offset 0.8,0 left front font ',9'
set label '70.6 Mrays/s' at first 83.7305, first 2 offset 0.8,0 left front font ',9'
set label '18.3 Mrays/s' at first 19.7034, first 1 offset 0.8,0 left front font ',9'
set label '27.7 Mrays/s' at first 29.3362, first 0 offset 0.8,0 left front font ',9'
plot NaN notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#1f5fb4' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle, '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 noborder lc rgb '#e08a1e' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 lc rgb '#202020' notitle
64.4016 3 52.2899 69.2954
70.6285 2 57.0117 83.7305
e
64.4016 3 52.2899 69.2954
70.6285 2 57.0117 83.7305
e
18.296 1 16.0936 19.7034
27.6524 0 23.2442 29.3362
e
18.296 1 16.0936 19.7034
27.6524 0 23.2442 29.3362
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
1 59.3542 42.4868 73.4667
2 50.6984 45.5351 54.4203
4 31.0615 28.3095 37.7836
8 23.0991 22.0641 23.4042
e
1 32.0508 22.9183 36.3482
2 32.0668 30.1334 33.6911
4 21.5208 19.7061 22.6748
8 16.057 15.0461 17.6776
e
1 28.8836 22.4045 32.4024
2 32.7011 31.2199 33.6509
4 21.6831 21.3086 24.6449
8 15.7557 15.2837 17.344
e
1 55.0582 45.1406 67.0754
2 45.2711 38.6355 53.2462
4 29.623 26.0024 30.3215
8 20.0603 19.4841 23.2776
e
1 41.1294 32.402 43.0799
2 29.0306 28.0004 30.3321
4 17.5751 16.8238 17.8534
8 7.60468 7.31347 8.16133
e
unset multiplot
