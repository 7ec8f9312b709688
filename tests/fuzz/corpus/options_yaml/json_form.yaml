{"images": 4, "checks": {"starts": 1, "stereo": false}}
