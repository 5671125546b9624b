# paprsek sweep's plot, written by paprsek from the sweep's rows
$s1 << EOD
20968 21965
80968 6551
320968 1695
1.28097e+06 423
5.12097e+06 114
EOD
$s2 << EOD
80968 6732
1.26097e+06 521
EOD
$s3 << EOD
20968 21965
25108 18015
64648 7732
145528 3697
299128 1774
EOD
$s4 << EOD
17588 16.1394
80328 18.8905
318408 18.5716
1.27073e+06 16.6214
5.08001e+06 25.6131
EOD
$s5 << EOD
17588 5.47887
80328 15.5165
318408 42.8393
1.27073e+06 111.524
5.08001e+06 519.593
EOD
$s6 << EOD
75208 17.597
1.25089e+06 16.4947
EOD
$s7 << EOD
75208 15.5997
1.25089e+06 111.04
EOD
$s8 << EOD
17588 14.6827
23668 19.2829
64488 20.2515
144888 21.146
298488 16.7364
EOD
$s9 << EOD
17588 5.21071
23668 12.0592
64488 14.0562
144888 25.5017
298488 43.9451
EOD
$s10 << EOD
17.2324 50
EOD
$s11 << EOD
21.6138 50
33.8392 50
61.415 50
128.175 50
545.206 50
EOD
$s12 << EOD
34.4719 20.4926
42.7699 26.0633
71.6383 32.1157
136.681 38.3298
508.844 43.7357
EOD
$s13 << EOD
41.6852 20.4926
42.8266 26.0633
69.5599 32.1157
141.448 38.3298
598.091 43.7357
EOD
$s14 << EOD
32.9583 50
127.549 50
EOD
$s15 << EOD
44.995 25.9981
154.235 37.2233
EOD
$s16 << EOD
42.3446 25.9981
147.558 37.2233
EOD
$s17 << EOD
19.8934 50
31.3421 50
34.2873 50
48.0932 50
60.4068 50
EOD
$s18 << EOD
32.3884 21.4642
33.6964 20.4926
46.1254 25.331
54.8858 28.7051
73.823 31.9059
EOD
$s19 << EOD
31.7242 21.4642
33.3817 20.4926
46.3848 25.331
54.4457 28.7051
80.5353 31.9059
EOD
$s20 << EOD
17588 126875
80328 98816
318408 98795
1.27073e+06 98758
5.08001e+06 98787
EOD
$s21 << EOD
20968 2511.89
80968 2511.89
320968 2511.89
1.28097e+06 2511.89
5.12097e+06 2511.89
EOD
$s22 << EOD
75208 116561
1.25089e+06 98784
EOD
$s23 << EOD
80968 2511.89
1.26097e+06 2511.89
EOD
$s24 << EOD
17588 126875
23668 115363
64488 98396
144888 98525
298488 98750
EOD
$s25 << EOD
20968 2511.89
25108 2511.89
64648 2511.89
145528 2511.89
299128 2511.89
EOD
set terminal pngcairo size 1600,980 font 'Sans,9' noenhanced background rgb 'white'
set output 'docs/report/sweep-spheres1000/sweep.png'
set multiplot title "paprsek sweep of spheres1000.json at 640x480, 3 frames a row (medians)\nAMD EPYC, 2 threads, avx2 (8 float lanes), GL: llvmpipe (LLVM 15.0.6, 256 bits), peer: Embree 3.13.5" font ',12'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.071875
set rmargin at screen 0.334375
set tmargin at screen 0.908163
set bmargin at screen 0.581633
set logscale x
set logscale y
set xrange [10000:1e+07]
set yrange [10:100000]
set title 'Wrong IDs: pixels whose buffered object is not the exact first hit' font ',11'
set xlabel 'triangles the ID pass draws (whole scene, log scale)'
set ylabel 'wrong-ID pixels (log scale; 0 below the break)'
set key at screen 0.346875,0.908163 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set format x '%.0s%c'
set ytics ("10" 10, "100" 100, "1k" 1000, "10k" 10000, "100k" 100000)
unset mytics
set label '20 tri/sphere' at screen 0.104386,0.863585 left front font ',9' tc rgb '#303030'
set label '80 tri/sphere' at screen 0.155727,0.811535 left front font ',9' tc rgb '#303030'
set label '320 tri/sphere' at screen 0.208065,0.763606 left front font ',9' tc rgb '#303030'
set label '1280 tri/sphere' at screen 0.26066,0.714395 left front font ',9' tc rgb '#303030'
set label '5120 tri/sphere' at screen 0.238756,0.667911 left front font ',9' tc rgb '#303030'
set label 'UV 8x6' at screen 0.120652,0.802323 left front font ',9' tc rgb '#303030'
set label 'UV 30x22' at screen 0.216212,0.721783 left front font ',9' tc rgb '#303030'
set label '2 px error' at screen 0.111234,0.847399 left front font ',9' tc rgb '#303030'
set label '1 px error' at screen 0.0945486,0.817412 left front font ',9' tc rgb '#303030'
set label '0.5 px error' at screen 0.178008,0.791253 left front font ',9' tc rgb '#303030'
set label '0.25 px error' at screen 0.1396,0.765221 left front font ',9' tc rgb '#303030'
plot $s1 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f5fb4' title 'icosphere', $s2 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2a9a3c' title 'UV sphere', $s3 using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d2561c' title 'pixel-error LOD'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.571875
set rmargin at screen 0.834375
set tmargin at screen 0.908163
set bmargin at screen 0.581633
set logscale x
set logscale y
set xrange [10000:1e+07]
set yrange [1:1000]
set title 'Frame time against triangles (id-exact, medians)' font ',11'
set xlabel 'triangles the ID pass draws (whole scene, log scale)'
set ylabel 'ms per frame (log scale; ID pass: draw + readback)'
set key at screen 0.846875,0.908163 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set format x '%.0s%c'
set format y '%g'
plot $s5 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#1f5fb4' title 'icosphere: ID pass', $s4 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#1f5fb4' title 'icosphere: CPU', $s7 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#2a9a3c' title 'UV sphere: ID pass', $s6 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#2a9a3c' title 'UV sphere: CPU', $s9 using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '#d2561c' title 'pixel-error LOD: ID pass', $s8 using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '#d2561c' title 'pixel-error LOD: CPU', 17.2324 with lines lw 2 lc rgb '#000000' title 'trace, no ID pass: 17.2 ms'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.071875
set rmargin at screen 0.334375
set tmargin at screen 0.428571
set bmargin at screen 0.102041
set logscale x
unset logscale y
set xrange [15.3861:669.862]
set yrange [20:52.5]
set title 'The trade-off: accuracy against frame time' font ',11'
set xlabel 'ms per frame (median, ID pass and CPU; log scale)'
set ylabel 'PSNR against the reference (dB)'
set key at screen 0.346875,0.428571 left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'
set xtics (20, 50, 100, 200, 500)
set mxtics 10
set ytics ("20" 20, "25" 25, "30" 30, "35" 35, "40" 40, "45" 45, "identical" 50)
unset mytics
set arrow from graph 0, first 47.5 to graph 1, first 47.5 nohead dt 2 lc rgb '#888888'
set label '20 tri/sphere' at screen 0.145581,0.116148 left front font ',9' tc rgb '#303030'
set label '80 tri/sphere' at screen 0.081673,0.162959 left front font ',9' tc rgb '#303030'
set label '320 tri/sphere' at screen 0.111025,0.223768 left front font ',9' tc rgb '#303030'
set label '1280 tri/sphere' at screen 0.230571,0.29536 left front font ',9' tc rgb '#303030'
set label 'UV 30x22' at screen 0.189663,0.264906 left front font ',9' tc rgb '#303030'
set label '2 px error' at screen 0.0739613,0.116752 left front font ',9' tc rgb '#303030'
set label '1 px error' at screen 0.153012,0.155602 left front font ',9' tc rgb '#303030'
set label '0.5 px error' at screen 0.164158,0.189502 left front font ',9' tc rgb '#303030'
set label '0.25 px error' at screen 0.191391,0.221661 left front font ',9' tc rgb '#303030'
plot $s10 using 1:2 with points pt 3 ps 2.2 lw 1.5 lc rgb '#000000' title 'trace (the exact reference)', $s11 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-exact (exact)', $s12 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-fallback', $s13 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#1f5fb4' title 'icosphere, id-raw', $s14 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-exact (exact)', $s15 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-fallback', $s16 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#2a9a3c' title 'UV sphere, id-raw', $s17 using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-exact (exact)', $s18 using 1:2 with points pt 9 ps 1.0 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-fallback', $s19 using 1:2 with points pt 5 ps 1.0 lw 1.5 lc rgb '#d2561c' title 'pixel-error LOD, id-raw'
reset
set grid lc rgb '#dddddd'
set lmargin at screen 0.571875
set rmargin at screen 0.834375
set tmargin at screen 0.428571
set bmargin at screen 0.102041
set logscale x
set logscale y
set xrange [10000:1e+07]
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
