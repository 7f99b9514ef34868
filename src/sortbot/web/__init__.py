"""The web console: the whole robot behind one page in any browser (``sortbot serve``).

``app.WebConsole`` serves a ``bridge.RobotBridge`` over a :class:`sortbot.robot.Robot`;
``console`` is the hub (many pages, one floor), ``security`` the access rules, ``protocol``
the websocket messages, ``scene3d`` what the 3-D view draws, ``page`` the page's wording,
``voice`` the optional speech. Needs the ``web`` extra. See ``docs/web.md``.
"""
