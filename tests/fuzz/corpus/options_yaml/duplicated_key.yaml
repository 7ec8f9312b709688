images: 3
images: 4
