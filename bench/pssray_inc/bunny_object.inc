// bench/compare.sh, pssray side: the bunny as the point set surface of its 35,947 scanned points.
#declare Bunny = point_set { "bunny.ply" }
