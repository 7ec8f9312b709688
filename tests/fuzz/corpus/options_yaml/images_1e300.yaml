images: 1e300
