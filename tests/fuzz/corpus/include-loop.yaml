include: [room.yaml, loop.yaml]
