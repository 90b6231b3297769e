names: World
