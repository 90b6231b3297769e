[robot, scene]
