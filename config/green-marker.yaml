# The thesis' green marker (OpenCV 8-bit HSV), e.g. for data/samples/usweep_d435.pcd:
#   seamline data/samples/usweep_d435.pcd --config config/green-marker.yaml --seam
#   seamline-cli extract-seam CLOUD -o PATH.txt --config config/green-marker.yaml
seam:
  color_space: hsv
  hue: [30, 50]
  sat: [80, 255]
  val: [0, 255]
