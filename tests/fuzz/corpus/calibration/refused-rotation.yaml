rotation: 5
translation: [0, 0, 0]
