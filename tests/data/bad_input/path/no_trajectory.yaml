points: []
