this is not XML <robot
