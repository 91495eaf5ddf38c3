#declare Tint = rgb <0.25, 0.5, 0.75>;
