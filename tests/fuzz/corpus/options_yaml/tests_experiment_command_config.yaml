costs: {edges: sobel}
