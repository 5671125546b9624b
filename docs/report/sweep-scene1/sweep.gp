# paprsek sweep's plot, written by paprsek from the sweep's rows
$s1 << EOD
3368 19246
10568 5665
39368 1488
154568 375
615368 104
EOD
$s2 << EOD
10568 5668
152168 438
EOD
$s3 << EOD
4328 14901
10148 5904
22328 2875
39368 1488
98888 645
EOD
$s4 << EOD
3368 13.9917
10568 19.768
39368 16.5777
154568 17.9719
615368 23.4458
EOD
$s5 << EOD
3368 4.11516
10568 7.18478
39368 11.8615
154568 25.1344
615368 76.6454
EOD
$s6 << EOD
10568 17.758
152168 16.2217
EOD
$s7 << EOD
10568 4.62872
152168 21.4158
EOD
$s8 << EOD
4328 18.5566
10148 17.5264
22328 22.5587
39368 16.488
98888 13.9428
EOD
$s9 << EOD
4328 2.94135
10148 4.56591
22328 7.3597
39368 7.78462
98888 16.5883
EOD
$s10 << EOD
12.1978 50
EOD
$s11 << EOD
18.1334 50
24.1248 50
28.2165 50
43.3304 50
100.382 50
EOD
$s12 << EOD
31.6378 21.6459
38.6654 27.4383
47.1332 33.384
57.5527 39.164
115.635 44.0869
EOD
$s13 << EOD
31.0887 21.6459
33.6619 33.384
34.4865 27.4383
52.4261 39.164
96.4522 44.0869
EOD
$s14 << EOD
22.5759 50
37.6374 50
EOD
$s15 << EOD
37.6641 27.489
49.9054 38.5307
EOD
$s16 << EOD
39.037 27.489
67.4925 38.5307
EOD
$s17 << EOD
21.4681 50
22.0909 50
24.3003 50
29.8946 50
30.531 50
EOD
$s18 << EOD
34.9316 27.2515
36.3891 30.5635
39.3267 22.8898
40.7838 33.384
49.2789 37.1809
EOD
$s19 << EOD
35.5912 22.8898
39.6201 27.2515
40.9119 37.1809
46.6305 30.5635
51.0896 33.384
EOD
$s20 << EOD
3368 115830
10568 74257
39368 57727
154568 57787
615368 57790
EOD
$s21 << EOD
3368 2511.89
10568 2511.89
39368 2511.89
154568 2511.89
615368 2511.89
EOD
$s22 << EOD
10568 87803
152168 57781
EOD
$s23 << EOD
10568 2511.89
152168 2511.89
EOD
$s24 << EOD
4328 98861
10148 74089
22328 57625
39368 57727
98888 57753
EOD
$s25 << EOD
4328 2511.89
10148 2511.89
22328 2511.89
39368 2511.89
98888 2511.89
EOD
set terminal pngcairo size 1600,980 font 'Sans,9' noenhanced background rgb 'white'
set output 'docs/report/sweep-scene1/sweep.png'
set multiplot title "paprsek sweep of scene1.json at 640x480, 3 frames a row (medians)\nAMD EPYC, 2 threads, avx2 (8 float lanes), GL: llvmpipe (LLVM 15.0.6, 256 bits), peer: Embree 3.13.5" font ',12'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.071875
set rmargin at screen 0.334375
set tmargin at screen 0.908163
set bmargin at screen 0.581633
set logscale x
set logscale y
set xrange [1000:1e+06]
set yrange [10:100000]
set title 'Wrong IDs: pixels whose buffered object is not the exact first hit' font ',11'
set xlabel 'triangles the ID pass draws (whole scene, log scale)'
set ylabel 'wrong-ID pixels (log scale; 0 below the break)'
set key at screen 0.346875,0.908163 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set format x '%.0s%c'
set ytics ("10" 10, "100" 100, "1k" 1000, "10k" 10000, "100k" 100000)
unset mytics
set label '20 tri/sphere' at screen 0.122395,0.8589 left front font ',9' tc rgb '#303030'
set label '80 tri/sphere' at screen 0.165849,0.806384 left front font ',9' tc rgb '#303030'
set label '320 tri/sphere' at screen 0.215825,0.758988 left front font ',9' tc rgb '#303030'
set label '1280 tri/sphere' at screen 0.267798,0.710125 left front font ',9' tc rgb '#303030'
set label '5120 tri/sphere' at screen 0.245737,0.664656 left front font ',9' tc rgb '#303030'
set label 'UV 30x22' at screen 0.223353,0.715631 left front font ',9' tc rgb '#303030'
set label '4 px error' at screen 0.131925,0.840671 left front font ',9' tc rgb '#303030'
set label '2 px error' at screen 0.111683,0.807849 left front font ',9' tc rgb '#303030'
set label '1 px error' at screen 0.194274,0.782338 left front font ',9' tc rgb '#303030'
set label '0.5 px error' at screen 0.154425,0.758988 left front font ',9' tc rgb '#303030'
set label '0.25 px error' at screen 0.250825,0.73851 left front font ',9' tc rgb '#303030'
plot $s1 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f5fb4' title 'icosphere', $s2 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2a9a3c' title 'UV sphere', $s3 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d2561c' title 'pixel-error LOD'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.571875
set rmargin at screen 0.834375
set tmargin at screen 0.908163
set bmargin at screen 0.581633
set logscale x
set logscale y
set xrange [1000:1e+06]
set yrange [1:100]
set title 'Frame time against triangles (id-exact, medians)' font ',11'
set xlabel 'triangles the ID pass draws (whole scene, log scale)'
set ylabel 'ms per frame (log scale; ID pass: draw + readback)'
set key at screen 0.846875,0.908163 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set format x '%.0s%c'
set format y '%g'
plot $s5 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'icosphere: ID pass', $s4 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#1f5fb4' title 'icosphere: CPU', $s7 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'UV sphere: ID pass', $s6 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#2a9a3c' title 'UV sphere: CPU', $s9 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'pixel-error LOD: ID pass', $s8 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#d2561c' title 'pixel-error LOD: CPU', 12.1978 with lines lw 2 lc rgb '#000000' title 'trace, no ID pass: 12.2 ms'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.071875
set rmargin at screen 0.334375
set tmargin at screen 0.428571
set bmargin at screen 0.102041
set logscale x
unset logscale y
set xrange [10.8909:129.511]
set yrange [20:52.5]
set title 'The trade-off: accuracy against frame time' font ',11'
set xlabel 'ms per frame (median, ID pass and CPU; log scale)'
set ylabel 'PSNR against the reference (dB)'
set key at screen 0.346875,0.428571 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set xtics (20, 50, 100)
set mxtics 10
set ytics ("20" 20, "25" 25, "30" 30, "35" 35, "40" 40, "45" 45, "identical" 50)
unset mytics
set arrow from graph 0, first 47.5 to graph 1, first 47.5 nohead dt 2 lc rgb '#888888'
set label '20 tri/sphere' at screen 0.121674,0.118577 left front font ',9' tc rgb '#303030'
set label '80 tri/sphere' at screen 0.132671,0.176774 left front font ',9' tc rgb '#303030'
set label '320 tri/sphere' at screen 0.125717,0.236511 left front font ',9' tc rgb '#303030'
set label '1280 tri/sphere' at screen 0.168303,0.301701 left front font ',9' tc rgb '#303030'
set label '5120 tri/sphere' at screen 0.23294,0.344044 left front font ',9' tc rgb '#303030'
set label 'UV 30x22' at screen 0.269648,0.288221 left front font ',9' tc rgb '#303030'
set label '4 px error' at screen 0.149176,0.138192 left front font ',9' tc rgb '#303030'
set label '2 px error' at screen 0.213171,0.174897 left front font ',9' tc rgb '#303030'
set label '1 px error' at screen 0.230445,0.208173 left front font ',9' tc rgb '#303030'
set label '0.5 px error' at screen 0.240127,0.236511 left front font ',9' tc rgb '#303030'
set label '0.25 px error' at screen 0.150785,0.274659 left front font ',9' tc rgb '#303030'
plot $s10 using 1:2 with points pt 3 ps 2.2 lw 1.5 lc rgb '#000000' title 'trace (the exact reference)', $s11 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-exact (exact)', $s12 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-fallback', $s13 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-raw', $s14 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-exact (exact)', $s15 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-fallback', $s16 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-raw', $s17 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-exact (exact)', $s18 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-fallback', $s19 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-raw'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.571875
set rmargin at screen 0.834375
set tmargin at screen 0.428571
set bmargin at screen 0.102041
set logscale x
set logscale y
set xrange [1000:1e+06]
set yrange [1000:1e+06]
set title 'What exactness costs: pixels traced again' font ',11'
set xlabel 'triangles the ID pass draws (whole scene, log scale)'
set ylabel 'pixels re-traced or fallen back (log; 0 below the break)'
set key at screen 0.846875,0.428571 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set format x '%.0s%c'
set ytics ("0" 2511.89, "10k" 10000, "100k" 100000, "1M" 1e+06)
unset mytics
set arrow from graph 0, first 5623.41 to graph 1, first 5623.41 nohead dt 2 lc rgb '#888888'
plot $s20 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'icosphere: id-exact', $s21 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 dt 2 lc rgb '#1f5fb4' title 'icosphere: id-fallback', $s22 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'UV sphere: id-exact', $s23 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 dt 2 lc rgb '#2a9a3c' title 'UV sphere: id-fallback', $s24 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'pixel-error LOD: id-exact', $s25 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 dt 2 lc rgb '#d2561c' title 'pixel-error LOD: id-fallback'
unset multiplot
