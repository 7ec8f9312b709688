images: 2.5
