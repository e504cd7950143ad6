planes: 3
